"""Limits on requests: body size, a rate per student, and CSRF tokens for forms.

* :class:`BodyLimit` is ASGI middleware refusing a body longer than its limit (``413``),
  whether or not the request says its length.
* :class:`RateLimit` lets each student make ``burst`` requests at once and ``rate`` a
  second after that (a token bucket per student).
* CSRF: a page sets a random ``dynsym_csrf`` cookie and puts the same value in its forms
  and in a ``<meta>`` the script sends back as ``X-CSRF-Token``; a state-changing request
  authenticated by a cookie must carry it (:func:`csrf_ok`). Requests with an
  ``Authorization: Bearer`` token are not sent by browsers on their own and need none.
* :class:`RequestLimits` holds the server's limits; each is also an option of ``dynsym
  serve`` (:data:`LIMIT_OPTIONS`: ``--check-burst 20``), a positive number.

Examples
--------
>>> limit = RateLimit(rate=1.0, burst=2, clock=iter([0.0, 0.0, 0.0, 1.5]).__next__)
>>> [limit.allow("ada") for _ in range(4)]
[True, True, False, True]
>>> csrf_ok("abc", "abc"), csrf_ok("abc", "abd"), csrf_ok(None, None)
(True, False, False)
>>> RequestLimits(check_burst=20).check_burst, LIMIT_OPTIONS["check_burst"]
(20, '--check-burst')
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field, fields

CSRF_COOKIE = "dynsym_csrf"
CSRF_HEADER = "x-csrf-token"
CSRF_FIELD = "csrf"


def new_csrf() -> str:
    # (secrets and hmac are imported where used: every dynsym command imports this
    # module, for the options of serve)
    import secrets
    return secrets.token_urlsafe(24)


def csrf_ok(cookie: str | None, sent: str | None) -> bool:
    """Whether the token ``sent`` with a form or header matches the cookie's."""
    import hmac
    return bool(cookie) and bool(sent) and hmac.compare_digest(cookie, sent)


def _limit(default, text: str):
    """A field of :class:`RequestLimits` with its option's help text."""
    return field(default=default, metadata={"help": text})


@dataclass(frozen=True)
class RequestLimits:
    """The server's limits on requests: body bytes; per student the checks and the
    previews a second after a burst; per client address the login attempts. Each is a
    positive number (refused otherwise)."""

    body_bytes: int = _limit(256 * 1024, "largest request body, in bytes")
    checks_per_second: float = _limit(1.0, "checks a second per student after a burst")
    check_burst: int = _limit(10, "checks a student may send at once")
    previews_per_second: float = _limit(10.0, "previews a second per student after a burst")
    preview_burst: int = _limit(30, "previews a student may send at once")
    logins_per_second: float = _limit(0.5, "login attempts a second per address after a "
                                           "burst")
    login_burst: int = _limit(10, "login attempts an address may make at once")

    def __post_init__(self):
        for limit in fields(self):
            value = getattr(self, limit.name)
            if not (isinstance(value, (int, float)) and 0 < value < float("inf")):
                raise ValueError(f"{limit.name} must be a positive number, not {value!r}")


#: The ``dynsym serve`` option of each limit (``check_burst``: ``--check-burst``).
LIMIT_OPTIONS = {limit.name: "--" + limit.name.replace("_", "-")
                 for limit in fields(RequestLimits)}


class RateLimit:
    """A token bucket per key: ``burst`` requests at once, refilled at ``rate`` a second."""

    def __init__(self, rate: float, burst: int, clock=time.monotonic):
        self.rate, self.burst, self.clock = rate, burst, clock
        self._buckets: dict[str, tuple[float, float]] = {}
        self._lock = threading.Lock()

    def allow(self, key: str) -> bool:
        """Take a token of ``key``'s bucket; ``False`` when it is empty."""
        with self._lock:
            now = self.clock()
            tokens, then = self._buckets.get(key, (float(self.burst), now))
            tokens = min(float(self.burst), tokens + (now - then) * self.rate)
            allowed = tokens >= 1.0
            self._buckets[key] = (tokens - 1.0 if allowed else tokens, now)
            return allowed

    def retry_after(self) -> int:
        """Seconds until one more request is allowed, rounded up."""
        return max(1, int(1.0 / self.rate + 0.999))


class BodyLimit:
    """ASGI middleware: a request body longer than ``limit`` bytes is refused (413)."""

    def __init__(self, app, limit: int):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        declared = dict(scope.get("headers") or ()).get(b"content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > self.limit):
            return await _refuse(send, self.limit)
        seen = 0

        async def bounded():
            nonlocal seen
            message = await receive()
            seen += len(message.get("body", b""))
            if seen > self.limit:
                raise TooLarge()
            return message
        try:
            await self.app(scope, bounded, send)
        except TooLarge:
            await _refuse(send, self.limit)


class TooLarge(Exception):
    """A request body went past the limit while it was read."""


async def _refuse(send, limit: int) -> None:
    body = f'{{"error": "the request is larger than the limit of {limit} bytes"}}'.encode()
    await send({"type": "http.response.start", "status": 413,
                "headers": [(b"content-type", b"application/json"),
                            (b"content-length", str(len(body)).encode())]})
    await send({"type": "http.response.body", "body": body})
