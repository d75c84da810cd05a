"""The function table by name: the names listed without the table are its names."""

from dynsym.queries.functions import FUNCTIONS
from dynsym.queries.table import FUNCTION_NAMES, FUNCTION_TABLE


def test_the_names_are_the_tables():
    assert FUNCTION_NAMES == set(FUNCTIONS)


def test_the_entries_are_the_tables():
    assert all(FUNCTION_TABLE[name] is FUNCTIONS[name] for name in FUNCTION_NAMES)
    assert len(FUNCTION_TABLE) == len(FUNCTIONS) and set(FUNCTION_TABLE) == set(FUNCTIONS)
    assert FUNCTION_TABLE.get("no_such_function") is None
