"""The web checker: problem pages, a JSON API and a gradebook (``dynsym serve``).

problems folder --catalogue--> problems --app--> pages, /api/check, /api/preview
                                                 submissions --store--> gradebook

:mod:`catalogue` finds the problems and derives each one's reference once, :mod:`preview`
says how an answer was read, :mod:`checking` checks a submission with the existing checker
(:mod:`dynsym.check`, in its sandbox), :mod:`store` keeps tokens and submissions (SQLite or
PostgreSQL through SQLAlchemy), :mod:`tokens` issues a class's tokens from a roster,
:mod:`gradebook` sums the submissions up, :mod:`guard` holds the
limits on requests (size, rate, CSRF), :mod:`app` is the Starlette application and
:mod:`command` the ``dynsym serve`` command.
"""
