"""Homework checking: students' answers against a problem's derived results.

answers text --read--> expression nodes --evaluate--> sympy values --compare--> Verdict

:mod:`answers` reads answers files (TOML), :mod:`reading` parses one answer (the DSL's
expression syntax, or LaTeX by :mod:`latex`), :mod:`reference` holds the results an answer
is compared with, :mod:`equivalence` decides equality, :mod:`feedback` says what is wrong,
:mod:`verdict` holds the outcome, :mod:`sandbox` runs each answer in a limited child
process, :mod:`checker` checks one answers file and :mod:`grading` a whole class.
"""
