"""The web checker as a Starlette application.

Pages: ``/`` (the problems), ``/problems/NAME`` (a problem: its statement, one input per
result with a live preview, and the feedback; the form also works without the script),
``/login``, ``/instructor`` (the gradebook) and ``/instructor/gradebook.csv``. API:
``POST /api/check`` ``{"problem": NAME, "answers": {name: text}}`` returns ``dynsym check
--format json``'s object (the stored submission's id in ``X-Submission-Id``; a request
sent again with the same ``Idempotency-Key`` header is stored once) and ``POST
/api/preview`` ``{"problem", "answer"}`` returns ``{"latex", "error", "column"}``.

Every request but the static files carries a token (``Authorization: Bearer TOKEN``, or
the cookie the login form sets), unless the server is ``open`` (a student's own machine).
The blocking work (deriving a problem, checking, the database) runs in worker threads; the
checks in the checker's sandbox, at most ``jobs`` at once.

Examples
--------
>>> from starlette.testclient import TestClient
>>> from dynsym.serve.store import Store
>>> app = create_app("problems/ch1", Store("sqlite://"), open_access=True)
>>> with TestClient(app) as client:
...     client.get("/").status_code, client.post("/api/check", json={}).status_code
(200, 403)
"""

from __future__ import annotations

import json
from pathlib import Path

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.middleware import Middleware
from starlette.requests import Request
from starlette.responses import JSONResponse, RedirectResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles
from starlette.templating import Jinja2Templates

from ..errors import DynsymError
from .catalogue import Catalogue, UnknownProblem
from .checking import Checker
from .gradebook import EXPORTS, entries
from .guard import (CSRF_COOKIE, CSRF_FIELD, CSRF_HEADER, BodyLimit, RateLimit,
                    RequestLimits, csrf_ok, new_csrf)
from .preview import preview
from .store import Account, Store

HERE = Path(__file__).parent
TOKEN_COOKIE = "dynsym_token"
#: The account of everyone on an open server.
OPEN_ACCOUNT = Account("open", "instructor")

#: Sent with every response: scripts, styles and fonts only from this server, no frames.
SECURITY_HEADERS = {
    "Content-Security-Policy": "default-src 'self'; script-src 'self'; style-src 'self' "
                               "'unsafe-inline'; font-src 'self'; img-src 'self' data:; "
                               "frame-ancestors 'none'; form-action 'self'; base-uri 'none'",
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
    "X-Frame-Options": "DENY",
}


class Service:
    """What the handlers share: the problems, the database, the checker, the limits."""

    def __init__(self, catalogue: Catalogue, store: Store, checker: Checker,
                 open_access: bool, limits: RequestLimits):
        self.catalogue, self.store, self.checker = catalogue, store, checker
        self.open_access = open_access
        self.check_rate = RateLimit(limits.checks_per_second, limits.check_burst)
        self.preview_rate = RateLimit(limits.previews_per_second, limits.preview_burst)
        self.login_rate = RateLimit(limits.logins_per_second, limits.login_burst)
        self.templates = Jinja2Templates(directory=str(HERE / "templates"))

    # ---- who is asking ---------------------------------------------------------------
    async def who(self, request: Request) -> tuple[Account | None, bool]:
        """The account of the request and whether it came with a bearer token."""
        header = request.headers.get("authorization", "")
        if header.lower().startswith("bearer "):
            token = header[7:].strip()
            return await run_in_threadpool(self.store.account, token), True
        if self.open_access:
            return OPEN_ACCOUNT, False
        token = request.cookies.get(TOKEN_COOKIE)
        found = await run_in_threadpool(self.store.account, token) if token else None
        return found, False

    async def student(self, request: Request, sent_csrf: str | None = None,
                      role: str = "student") -> Account:
        """The account of a state-changing or reading request, or the HTTP error: 401
        without a valid token, 403 without the CSRF token (cookie authentication) or the
        role."""
        account, bearer = await self.who(request)
        if account is None:
            raise HTTPException(401, "a valid token is needed: log in at /login")
        if request.method == "POST" and not bearer:
            sent = sent_csrf if sent_csrf is not None else request.headers.get(CSRF_HEADER)
            if not csrf_ok(request.cookies.get(CSRF_COOKIE), sent):
                raise HTTPException(403, "the form's CSRF token is missing or wrong: "
                                         "reload the page")
        if role == "instructor" and account.role != "instructor":
            raise HTTPException(403, "this page is the instructor's")
        return account

    async def problem(self, name: str):
        try:
            return await run_in_threadpool(self.catalogue.get, name)
        except UnknownProblem as exc:
            raise HTTPException(404, exc.diagnostics[0].message) from None
        except DynsymError as exc:            # the instructor's problem file is unusable
            raise HTTPException(500, f"the problem file cannot be used (tell the "
                                     f"instructor):\n{exc.render()}") from None

    def page(self, request: Request, template: str, context: dict, status: int = 200):
        """A page with a CSRF token in its forms, and the cookie that holds it."""
        csrf = request.cookies.get(CSRF_COOKIE) or new_csrf()
        response = self.templates.TemplateResponse(
            request, template, {"csrf": csrf, "open": self.open_access, **context},
            status_code=status)
        response.set_cookie(CSRF_COOKIE, csrf, httponly=True, samesite="strict",
                            secure=request.url.scheme == "https")
        return response


async def _json(request: Request) -> dict:
    try:
        body = json.loads(await request.body())
    except (ValueError, UnicodeDecodeError) as exc:
        raise HTTPException(400, f"the body is not JSON: {exc}") from None
    except RecursionError:
        raise HTTPException(400, "the body is not JSON this server reads: nested too "
                                 "deeply") from None
    if not isinstance(body, dict):
        raise HTTPException(400, "the body must be a JSON object")
    return body


def _text(body: dict, key: str) -> str:
    value = body.get(key)
    if not isinstance(value, str):
        raise HTTPException(400, f"'{key}' must be a text (a JSON string)")
    return value


def _limited(rate: RateLimit, who: Account | str) -> None:
    """Refuse (429) a request over ``who``'s rate: a student's, or a client address's."""
    if not rate.allow(who.student if isinstance(who, Account) else who):
        raise HTTPException(429, "too many requests: wait a moment and try again",
                            headers={"Retry-After": str(rate.retry_after())})


async def _submit(service: Service, account: Account, name: str, answers,
                  key: str | None = None) -> tuple[dict, int]:
    """Check and store a submission (committed before it is answered); one sent again
    with the key of a stored one gets that one's report."""
    _limited(service.check_rate, account)
    if key is not None:
        stored = await run_in_threadpool(service.store.find, account.student, key)
        if stored is not None:
            return stored.report, stored.id
    problem = await service.problem(name)
    try:
        report = await run_in_threadpool(service.checker.check, problem, answers)
    except DynsymError as exc:
        raise HTTPException(400, "; ".join(d.message for d in exc.diagnostics)) from None
    stored = await run_in_threadpool(service.store.record, account.student, name, answers,
                                     report, key)
    return report, stored


def _routes(service: Service) -> list:
    async def home(request: Request):
        account, _ = await service.who(request)
        if account is None:
            return RedirectResponse("/login", 303)
        catalogue = service.catalogue
        return service.page(request, "home.html", {
            "account": account, "problems": [(n, catalogue.title(n)) for n in catalogue.names]})

    async def login(request: Request):
        if request.method == "GET":
            return service.page(request, "login.html", {"error": None})
        form = await request.form()
        if not csrf_ok(request.cookies.get(CSRF_COOKIE), form.get(CSRF_FIELD)):
            raise HTTPException(403, "the form's CSRF token is missing or wrong: reload "
                                     "the page")
        _limited(service.login_rate, request.client.host if request.client else "?")
        token = str(form.get("token", "")).strip()
        account = await run_in_threadpool(service.store.account, token) if token else None
        if account is None:
            return service.page(request, "login.html", {"error": "unknown token"}, 401)
        target = "/instructor" if account.role == "instructor" else "/"
        response = RedirectResponse(target, 303)
        response.set_cookie(TOKEN_COOKIE, token, httponly=True, samesite="strict",
                            secure=request.url.scheme == "https")
        return response

    async def problem_page(request: Request):
        name = request.path_params["name"]
        answers, report = {}, None
        if request.method == "POST":                      # the form, without the script
            form = await request.form()
            account = await service.student(request, str(form.get(CSRF_FIELD, "")))
            problem = await service.problem(name)
            answers = {f.name: str(form.get(f.name, "")) for f in problem.finds}
            report, _ = await _submit(service, account, name, answers)
        else:
            account = await service.student(request)
        problem = await service.problem(name)
        results = {r["name"]: r for r in report["results"]} if report else {}
        return service.page(request, "problem.html", {
            "account": account, "problem": problem, "answers": answers, "report": report,
            "results": results})

    async def api_check(request: Request):
        account = await service.student(request)
        body = await _json(request)
        key = request.headers.get("idempotency-key")
        if key is not None and not 0 < len(key) <= 100:
            raise HTTPException(400, "the Idempotency-Key header is 1 to 100 characters")
        report, stored = await _submit(service, account, _text(body, "problem"),
                                       body.get("answers"), key)
        return JSONResponse(report, headers={"X-Submission-Id": str(stored)})

    async def api_preview(request: Request):
        account = await service.student(request)
        _limited(service.preview_rate, account)
        body = await _json(request)
        problem = await service.problem(_text(body, "problem"))
        text = _text(body, "answer")
        if len(text) > problem.settings.limits.max_statement_chars:
            raise HTTPException(400, "the answer is too long")
        shown = await run_in_threadpool(preview, problem.reference.model, text,
                                        problem.settings.limits)
        return JSONResponse(shown.to_dict())

    async def instructor(request: Request):
        account = await service.student(request, role="instructor")
        table = entries(await run_in_threadpool(service.store.submissions))
        return service.page(request, "instructor.html", {
            "account": account, "entries": table, "exports": list(EXPORTS)})

    async def export(request: Request):
        await service.student(request, role="instructor")
        kind = request.query_params.get("format", "plain")
        if kind not in EXPORTS:
            raise HTTPException(400, f"unknown format '{kind}'; one of {', '.join(EXPORTS)}")
        table = entries(await run_in_threadpool(service.store.submissions))
        return Response(EXPORTS[kind](table), media_type="text/csv", headers={
            "Content-Disposition": f'attachment; filename="gradebook-{kind}.csv"'})

    return [
        Route("/", home),
        Route("/login", login, methods=["GET", "POST"]),
        Route("/problems/{name:path}", problem_page, methods=["GET", "POST"]),
        Route("/api/check", api_check, methods=["POST"]),
        Route("/api/preview", api_preview, methods=["POST"]),
        Route("/instructor", instructor),
        Route("/instructor/gradebook.csv", export),
        Mount("/static", StaticFiles(directory=str(HERE / "static")), name="static"),
    ]


def _errors(service: Service):
    async def http_error(request: Request, exc: HTTPException):
        headers = dict(exc.headers or {})
        if request.url.path.startswith("/api/") or request.method != "GET":
            return JSONResponse({"error": exc.detail}, exc.status_code, headers=headers)
        if exc.status_code == 401:
            return RedirectResponse("/login", 303)
        return service.page(request, "error.html", {"status": exc.status_code,
                                                    "message": exc.detail}, exc.status_code)
    return {HTTPException: http_error}


class SecurityHeaders:
    """ASGI middleware adding :data:`SECURITY_HEADERS` to every response."""

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        extra = [(k.lower().encode(), v.encode()) for k, v in SECURITY_HEADERS.items()]

        async def with_headers(message):
            if message["type"] == "http.response.start":
                message = {**message, "headers": [*message.get("headers", []), *extra]}
            await send(message)
        await self.app(scope, receive, with_headers)


def create_app(problems, store: Store, open_access: bool = False, jobs: int | None = None,
               limits: RequestLimits = RequestLimits()) -> Starlette:
    """The web checker of the folder ``problems``, storing submissions in ``store``.

    Parameters
    ----------
    problems : path
        A folder of ``.dyn`` problem files (subfolders too).
    store : Store
        Tokens and submissions.
    open_access : bool
        No tokens: everyone may check and see the gradebook (a student's own machine).
    jobs : int, optional
        Checks run at once (default: the number of CPUs).
    limits : RequestLimits
        Body size and rates per student.
    """
    service = Service(Catalogue(problems), store, Checker(jobs), open_access, limits)
    middleware = [Middleware(SecurityHeaders), Middleware(BodyLimit, limit=limits.body_bytes)]
    app = Starlette(routes=_routes(service), middleware=middleware,
                    exception_handlers=_errors(service))
    app.state.service = service
    return app
