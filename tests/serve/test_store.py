"""The gradebook's storage, on SQLite and on a real PostgreSQL server (started for the
test where PostgreSQL is installed)."""

from __future__ import annotations

import glob
import os
import pwd
import shutil
import subprocess
import tempfile

import pytest

from dynsym.serve.store import Store, StoreError, digest

from .live import free_port


def _postgres_bin(name: str) -> str | None:
    found = sorted(glob.glob(f"/usr/lib/postgresql/*/bin/{name}"))
    return found[-1] if found else shutil.which(name)


@pytest.fixture(scope="module")
def postgresql():
    """The URL of a PostgreSQL server of its own, in a temporary folder."""
    pytest.importorskip("psycopg", reason="psycopg is not installed (pip install "
                        "'.[test]'): the PostgreSQL gradebook test is NOT run")
    initdb, pg_ctl = _postgres_bin("initdb"), _postgres_bin("pg_ctl")
    if initdb is None or pg_ctl is None:
        pytest.skip("PostgreSQL is not installed (Debian: apt-get install postgresql): the "
                    "PostgreSQL gradebook test is NOT run")
    run_as = []
    folder = tempfile.mkdtemp(prefix="dynsym-pg-")
    if os.geteuid() == 0:                     # the server refuses to run as root
        try:
            owner = pwd.getpwnam("postgres")
        except KeyError:
            pytest.skip("running as root without a postgres user: the PostgreSQL "
                        "gradebook test is NOT run")
        os.chown(folder, owner.pw_uid, owner.pw_gid)
        run_as = ["runuser", "-u", "postgres", "--"]
    port = free_port()
    data = os.path.join(folder, "data")
    quiet = dict(check=True, capture_output=True)
    subprocess.run([*run_as, initdb, "-D", data, "-A", "trust", "-U", "dynsym"], **quiet)
    subprocess.run([*run_as, pg_ctl, "-D", data, "-w", "-l", os.path.join(folder, "log"),
                    "-o", f"-k {folder} -p {port} -c listen_addresses=''", "start"], **quiet)
    try:
        yield f"postgresql://dynsym@/postgres?host={folder}&port={port}"
    finally:
        subprocess.run([*run_as, pg_ctl, "-D", data, "-m", "immediate", "stop"], **quiet)
        shutil.rmtree(folder, ignore_errors=True)


@pytest.fixture(params=["sqlite", "postgresql"])
def url(request, tmp_path):
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'book.sqlite'}"
    return request.getfixturevalue("postgresql")


def test_tokens_and_submissions_survive_reopening_the_database(url):
    store = Store(url)
    ada = store.issue(f"ada-{id(store)}")
    first = store.record(f"ada-{id(store)}", "p", {"v": "1"}, {"score": 0.5}, key="k")
    again = store.record(f"ada-{id(store)}", "p", {"v": "2"}, {"score": 1.0}, key="k")
    other = store.record(f"ada-{id(store)}", "p", {"v": "3"}, {"score": 1.0})
    store.close()
    reopened = Store(url)
    assert reopened.account(ada).student == f"ada-{id(store)}"
    assert reopened.account("not a token") is None
    mine = [s for s in reopened.submissions("p") if s.student == f"ada-{id(store)}"]
    assert first == again and [(s.id, s.answers, s.score, s.key) for s in mine] == \
        [(first, {"v": "1"}, 0.5, "k"), (other, {"v": "3"}, 1.0, None)]
    reopened.close()


def test_the_web_checker_keeps_its_gradebook_in_postgresql(postgresql, problems):
    from dynsym.serve.app import create_app

    from .conftest import RIGHT, client_of
    store = Store(postgresql)
    token = store.issue("pg-ada")
    with client_of(create_app(problems, store)) as client:
        answered = client.post("/api/check", json={"problem": "slotted", "answers": RIGHT},
                               headers={"Authorization": f"Bearer {token}"})
    assert answered.json()["score"] == 1.0
    mine, = [s for s in Store(postgresql).submissions("slotted") if s.student == "pg-ada"]
    assert mine.id == int(answered.headers["x-submission-id"]) and mine.answers == RIGHT


def test_a_new_token_revokes_the_old_one_and_tokens_are_stored_as_digests(tmp_path):
    url = f"sqlite:///{tmp_path / 'book.sqlite'}"
    store = Store(url)
    old = store.issue("bob")
    new = store.issue("bob")
    assert store.account(old) is None and store.account(new).student == "bob"
    written = b"".join(path.read_bytes() for path in tmp_path.iterdir())
    assert new.encode() not in written and digest(new).encode() in written
    with pytest.raises(StoreError, match="unknown role 'admin'"):
        store.issue("bob", role="admin")


def test_an_unreachable_database_is_a_clear_error(tmp_path):
    with pytest.raises(StoreError, match="cannot open the database sqlite:///"):
        Store(f"sqlite:///{tmp_path}/no/such/folder/book.sqlite")
    with pytest.raises(StoreError, match=r"postgresql\+psycopg://ada:\*\*\*@"):
        Store("postgresql://ada:secret@127.0.0.1:1/db?connect_timeout=2")
