"""The compile cache's folder: private, digests checked, never a reason to fail."""

import os
import subprocess
import sys

import pytest

from dynsym import cache


@pytest.fixture
def configured(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    monkeypatch.setenv("DYNSYM_CACHE", str(folder))
    cache.fallback.cache_clear()
    yield folder
    cache.fallback.cache_clear()


def test_the_folder_is_created_private(configured):
    assert cache.folder() == configured
    assert configured.stat().st_mode & 0o777 == 0o700


@pytest.mark.parametrize("mode", [0o777, 0o770, 0o722])
def test_a_folder_others_can_write_is_refused_once(configured, mode, capsys):
    configured.mkdir()
    configured.chmod(mode)
    used = cache.folder()
    assert used != configured and used.stat().st_mode & 0o077 == 0
    assert cache.folder() == used
    warning, = capsys.readouterr().err.splitlines()          # one line, said once
    assert f"not using the compile cache {configured} (DYNSYM_CACHE)" in warning
    assert f"mode {mode:04o}" in warning and f"chmod 700 {configured}" in warning


@pytest.mark.skipif(os.geteuid() != 0, reason="giving a folder away needs root")
def test_a_folder_of_another_user_is_refused(configured, capsys):
    configured.mkdir(mode=0o700)
    os.chown(configured, 65534, 65534)
    assert cache.folder() != configured
    assert "belongs to another user (uid 65534)" in capsys.readouterr().err


def test_only_the_recorded_bytes_are_read(configured):
    path = cache.folder() / "m.so"
    cache.keep(path, b"module")
    assert cache.read(path) == b"module"
    for damage in (b"", b"modul", b"planted"):
        path.write_bytes(damage)
        assert cache.read(path) is None
    path.write_bytes(b"module")
    os.remove(str(path) + cache.DIGEST)
    assert cache.read(path) is None


def test_keep_renames_a_file_into_place(configured, tmp_path):
    built = cache.folder() / "built.so"
    built.write_bytes(b"binary")
    target = cache.keep(configured / "m.so", source=built)
    assert not built.exists() and cache.read(target) == b"binary"


def test_sweep_removes_what_dead_processes_left(configured):
    folder = cache.folder()
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True).stdout.strip()
    (folder / f".tmp-{dead}-work").mkdir()
    (folder / "prepared").mkdir()
    (folder / "prepared" / f".tmp-{dead}-entry").write_text("partial")
    mine = folder / f".tmp-{os.getpid()}-work"
    mine.mkdir()
    assert sorted(p.name for p in cache.sweep(folder)) == [f".tmp-{dead}-entry",
                                                            f".tmp-{dead}-work"]
    assert sorted(p.name for p in folder.rglob("*")) == [mine.name, "prepared"]
