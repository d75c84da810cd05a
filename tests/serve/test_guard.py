"""Request limits: the token bucket per student, the body limit, CSRF tokens."""

from __future__ import annotations

import asyncio
import subprocess
import sys

from dynsym.serve.guard import BodyLimit, RateLimit, csrf_ok, new_csrf


def test_the_bucket_refills_at_its_rate_and_holds_at_most_its_burst():
    now = [0.0]
    limit = RateLimit(rate=2.0, burst=3, clock=lambda: now[0])
    assert [limit.allow("ada") for _ in range(4)] == [True, True, True, False]
    assert limit.allow("bob")                               # each student has a bucket
    now[0] = 0.5                                            # one token back
    assert [limit.allow("ada") for _ in range(2)] == [True, False]
    now[0] = 100.0                                          # full again, not 200 tokens
    assert sum(limit.allow("ada") for _ in range(10)) == 3
    assert RateLimit(rate=0.25, burst=1).retry_after() == 4


def test_csrf_tokens_are_random_and_compared_whole():
    a, b = new_csrf(), new_csrf()
    assert a != b and len(a) >= 32
    assert csrf_ok(a, a) and not csrf_ok(a, b) and not csrf_ok(a, "") and not csrf_ok("", "")


def _run(limit: int, chunks, headers=()):
    seen, sent = [], []

    async def app(scope, receive, send):
        while True:
            message = await receive()
            seen.append(message.get("body", b""))
            if not message.get("more_body"):
                break
        await send({"type": "http.response.start", "status": 200, "headers": []})
        await send({"type": "http.response.body", "body": b"ok"})

    queue = [{"type": "http.request", "body": c, "more_body": i < len(chunks) - 1}
             for i, c in enumerate(chunks)]

    async def receive():
        return queue.pop(0)

    async def send(message):
        sent.append(message)
    scope = {"type": "http", "headers": list(headers)}
    asyncio.run(BodyLimit(app, limit)(scope, receive, send))
    return sent[0]["status"], b"".join(seen)


def test_a_body_past_the_limit_is_refused_declared_or_not():
    assert _run(10, [b"12345", b"12345"]) == (200, b"1234512345")
    assert _run(10, [b"12345", b"123456"])[0] == 413
    assert _run(10, [b"1"], [(b"content-length", b"11")]) == (413, b"")
    assert _run(10, [b"1"], [(b"content-length", b"-1")]) == (413, b"")


def test_the_command_starts_without_the_tokens_modules():
    """The parser of ``dynsym serve`` (and of the completion script, every command's)
    imports this module (serve's options) without secrets (base64, random) and hmac, which
    only serve's requests use."""
    probe = ("import sys, dynsym.cli; dynsym.cli._parser('serve'); "
             "print(sorted({'secrets', 'hmac', 'dynsym.serve.guard'} & set(sys.modules)))")
    run = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         timeout=120)
    assert run.stdout.strip() == "['dynsym.serve.guard']", run.stdout + run.stderr
