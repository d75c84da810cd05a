"""The text of a file dynsym reads (a problem file, an answers file, a check file).

Examples
--------
>>> decode("\\ufeffframe N\\n".encode("utf-8"), "p.dyn")      # a byte order mark is dropped
'frame N\\n'
>>> decode(b"frame N\\n\\xff", "p.dyn")          # doctest: +ELLIPSIS
Traceback (most recent call last):
...
dynsym.errors.DynsymError: p.dyn:2:1: error: the file is not UTF-8 text (byte 0xff)...
"""

from __future__ import annotations

from .errors import Diagnostic, DynsymError, Source, Span

#: What some Windows editors write at the start of a UTF-8 file.
BYTE_ORDER_MARK = "\ufeff"


def decode(data: bytes, name: str, error: type[DynsymError] = DynsymError) -> str:
    """UTF-8 text of a file's bytes, without a leading byte order mark.

    Raises
    ------
    DynsymError
        (of the class ``error``) located at the first byte that is not UTF-8.
    """
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[:exc.start]
        line = before.count(b"\n") + 1
        column = exc.start - (before.rfind(b"\n") + 1) + 1
        source = Source(name, data.decode("utf-8", errors="replace"))
        raise error(Diagnostic(f"the file is not UTF-8 text (byte 0x{data[exc.start]:02x})",
                               Span(source, line, column, line, column + 1))) from None
    return text.removeprefix(BYTE_ORDER_MARK)


__all__ = ["BYTE_ORDER_MARK", "decode"]
