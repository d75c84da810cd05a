"""The gradebook's storage: students' tokens and every submission, through SQLAlchemy.

One database URL says where: ``sqlite:///PATH`` (the default, a file beside the problems)
or ``postgresql+psycopg://USER@HOST/DB`` for a department's server (a bare
``postgresql://`` URL is read as psycopg 3's). A submission is committed before the
checker's answer is sent, so an acknowledged submission is never lost when the server is
killed; one sent again with the same key (a retry after a lost connection) is stored once.
Tokens are kept as their SHA-256 digests, never as given.

Examples
--------
>>> store = Store("sqlite://")
>>> token = store.issue("ada")
>>> store.account(token)
Account(student='ada', role='student')
>>> first = store.record("ada", "ch1/spin", {"w": "3*N.z"}, {"score": 1.0}, key="k1")
>>> store.record("ada", "ch1/spin", {"w": "3*N.z"}, {"score": 1.0}, key="k1") == first
True
>>> [(s.student, s.problem, s.score) for s in store.submissions()]
[('ada', 'ch1/spin', 1.0)]
>>> store.find("ada", "k1").id == first, store.find("ada", "k2")
(True, None)
"""

from __future__ import annotations

import hashlib
import json
import secrets
from dataclasses import dataclass
from datetime import datetime, timezone

import sqlalchemy as sa
from sqlalchemy.exc import IntegrityError, SQLAlchemyError
from sqlalchemy.pool import StaticPool

from ..errors import DynsymError

ROLES = ("student", "instructor")

_META = sa.MetaData()
ACCOUNTS = sa.Table(
    "accounts", _META,
    sa.Column("token_sha256", sa.String(64), primary_key=True),
    sa.Column("student", sa.String(200), nullable=False, index=True),
    sa.Column("role", sa.String(20), nullable=False),
    sa.Column("issued", sa.DateTime(timezone=True), nullable=False))
SUBMISSIONS = sa.Table(
    "submissions", _META,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column("student", sa.String(200), nullable=False, index=True),
    sa.Column("problem", sa.String(500), nullable=False, index=True),
    sa.Column("key", sa.String(100), nullable=True),
    sa.Column("answers", sa.Text, nullable=False),
    sa.Column("score", sa.Float, nullable=False),
    sa.Column("report", sa.Text, nullable=False),
    sa.Column("received", sa.DateTime(timezone=True), nullable=False),
    sa.UniqueConstraint("student", "key", name="one_per_key"))


class StoreError(DynsymError, RuntimeError):
    """The database cannot be opened or used."""


@dataclass(frozen=True)
class Account:
    """Whose token it is, and whether they are a student or the instructor."""

    student: str
    role: str


@dataclass(frozen=True)
class Submission:
    """One stored submission: the answers as sent and the checker's report."""

    id: int
    student: str
    problem: str
    answers: dict
    score: float
    report: dict
    received: datetime
    key: str | None = None


def digest(token: str) -> str:
    """The SHA-256 digest of ``token`` in hexadecimal: what the database keeps of it.

    Examples
    --------
    >>> digest("abc")[:16]
    'ba7816bf8f01cfea'
    """
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


def engine_url(url: str) -> str:
    """``url`` with psycopg 3 as the driver of a bare ``postgresql://`` URL.

    Examples
    --------
    >>> engine_url("postgresql://ada@db.example.edu/course"), engine_url("sqlite:///x.db")
    ('postgresql+psycopg://ada@db.example.edu/course', 'sqlite:///x.db')
    """
    if url.startswith(("postgresql://", "postgres://")):
        return "postgresql+psycopg://" + url.split("://", 1)[1]
    return url


class Store:
    """The database at ``url``, its tables created when missing."""

    def __init__(self, url: str):
        try:
            options = {}
            if url.startswith("sqlite"):
                # one connection per thread, waiting (not failing) while another writes
                options["connect_args"] = {"check_same_thread": False, "timeout": 30}
                if sa.make_url(url).database in (None, "", ":memory:"):
                    options["poolclass"] = StaticPool     # one database, not one a thread
            self.engine = sa.create_engine(engine_url(url), **options)
            if url.startswith("sqlite"):
                sa.event.listen(self.engine, "connect", _sqlite_pragmas)
            _META.create_all(self.engine)
        except (SQLAlchemyError, ImportError) as exc:
            reason = str(getattr(exc, "orig", None) or exc).splitlines()[0]
            raise StoreError(f"cannot open the database {_safe(url)}: {reason}") from None

    def issue(self, student: str, role: str = "student") -> str:
        """A new token for ``student`` (their earlier tokens are revoked)."""
        if role not in ROLES:
            raise StoreError(f"unknown role {role!r}; expected one of {', '.join(ROLES)}")
        token = secrets.token_urlsafe(24)
        with self.engine.begin() as db:
            db.execute(ACCOUNTS.delete().where((ACCOUNTS.c.student == student)
                                               & (ACCOUNTS.c.role == role)))
            db.execute(ACCOUNTS.insert().values(token_sha256=digest(token), student=student,
                                                role=role, issued=_now()))
        return token

    def account(self, token: str) -> Account | None:
        """Whose ``token`` this is (``None`` for an unknown one)."""
        with self.engine.connect() as db:
            row = db.execute(sa.select(ACCOUNTS.c.student, ACCOUNTS.c.role)
                             .where(ACCOUNTS.c.token_sha256 == digest(token))).first()
        return Account(row.student, row.role) if row else None

    def record(self, student: str, problem: str, answers: dict, report: dict,
               key: str | None = None) -> int:
        """Store a submission (committed on return) and give its id; with a ``key``
        already stored for this student, the id of that one instead (nothing added)."""
        values = dict(student=student, problem=problem, key=key,
                      answers=json.dumps(answers), score=float(report.get("score", 0.0)),
                      report=json.dumps(report), received=_now())
        try:
            with self.engine.begin() as db:
                return db.execute(SUBMISSIONS.insert().values(**values)).inserted_primary_key[0]
        except IntegrityError:
            with self.engine.connect() as db:
                return db.execute(sa.select(SUBMISSIONS.c.id).where(
                    (SUBMISSIONS.c.student == student) & (SUBMISSIONS.c.key == key))).scalar_one()

    def submissions(self, problem: str | None = None) -> list[Submission]:
        """Every submission (of ``problem``), oldest first."""
        query = sa.select(SUBMISSIONS).order_by(SUBMISSIONS.c.id)
        if problem is not None:
            query = query.where(SUBMISSIONS.c.problem == problem)
        return self._read(query)

    def find(self, student: str, key: str) -> Submission | None:
        """The submission ``student`` sent with ``key``, if it is stored."""
        found = self._read(sa.select(SUBMISSIONS).where((SUBMISSIONS.c.student == student)
                                                        & (SUBMISSIONS.c.key == key)))
        return found[0] if found else None

    def _read(self, query) -> list[Submission]:
        with self.engine.connect() as db:
            rows = db.execute(query).all()
        return [Submission(r.id, r.student, r.problem, json.loads(r.answers), r.score,
                           json.loads(r.report), r.received, r.key) for r in rows]

    def close(self) -> None:
        self.engine.dispose()


def _sqlite_pragmas(connection, record) -> None:
    """Write-ahead logging: readers do not wait for a writer; a commit is on disk when
    it returns (``synchronous=FULL``)."""
    cursor = connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA synchronous=FULL")
    cursor.close()


def _safe(url: str) -> str:
    """``url`` without its password."""
    try:
        return sa.make_url(engine_url(url)).render_as_string(hide_password=True)
    except SQLAlchemyError:
        return "(an unreadable URL)"


def _now() -> datetime:
    return datetime.now(timezone.utc)
