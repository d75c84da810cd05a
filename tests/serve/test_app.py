"""The web checker's pages and API, through Starlette's test client."""

from __future__ import annotations

import json

from dynsym.cli import main
from dynsym.serve.app import RequestLimits, create_app
from dynsym.serve.guard import CSRF_COOKIE

from .conftest import RIGHT, client_of


def _bearer(token):
    return {"Authorization": f"Bearer {token}"}


def test_api_check_returns_exactly_dynsym_checks_json(served, problems, tmp_path, capsys):
    client, store, ada, _ = served
    answers = {"v": RIGHT["v"], "a": "36*N.y", "sdot": "6.00"}
    response = client.post("/api/check", json={"problem": "slotted", "answers": answers},
                           headers=_bearer(ada))
    assert response.status_code == 200
    sheet = tmp_path / "answers.toml"
    sheet.write_text("[answers]\n" + "".join(f"{k} = '{v}'\n" for k, v in answers.items()))
    main(["check", str(problems / "slotted.dyn"), "--answers", str(sheet), "--format", "json"])
    assert response.json() == json.loads(capsys.readouterr().out)
    stored, = store.submissions()
    assert (stored.id, stored.student, stored.problem, stored.answers, stored.score) == \
        (int(response.headers["x-submission-id"]), "ada", "slotted", answers, 0.5)


def test_every_request_needs_a_token_and_the_gradebook_the_instructors(served):
    client, _, ada, prof = served
    body = {"problem": "slotted", "answers": {}}
    assert client.post("/api/check", json=body).status_code == 401
    assert client.post("/api/check", json=body, headers=_bearer("forged")).status_code == 401
    page = client.get("/problems/slotted", follow_redirects=False)
    assert (page.status_code, page.headers["location"]) == (303, "/login")
    assert client.get("/instructor", headers=_bearer(ada)).status_code == 403
    assert client.get("/instructor/gradebook.csv", headers=_bearer(ada)).status_code == 403
    assert client.get("/instructor", headers=_bearer(prof)).status_code == 200


def test_login_sets_the_cookie_and_cookie_posts_need_the_csrf_token(served):
    client, _, ada, _ = served
    client.get("/login")
    csrf = client.cookies[CSRF_COOKIE]
    assert client.post("/login", data={"token": ada}).status_code == 403    # no CSRF field
    wrong = client.post("/login", data={"token": "nope", "csrf": csrf})
    assert wrong.status_code == 401 and "unknown token" in wrong.text
    assert client.post("/login", data={"token": ada, "csrf": csrf},
                       follow_redirects=False).headers["location"] == "/"
    body = {"problem": "slotted", "answers": {"sdot": "6"}}
    refused = client.post("/api/check", json=body)
    assert refused.status_code == 403 and "CSRF" in refused.json()["error"]
    assert client.post("/api/check", json=body, headers={"X-CSRF-Token": "x"}).status_code \
        == 403
    assert client.post("/api/check", json=body, headers={"X-CSRF-Token": csrf}).json()[
        "results"][0] == {"name": "sdot", "correct": True, "score": 1.0,
                          "feedback": "correct (symbolic)"}
    form = client.post("/problems/slotted", data={"sdot": "6"})
    assert form.status_code == 403


def test_the_form_works_without_the_script_and_never_renders_an_answer_as_html(served):
    client, _, ada, prof = served
    client.post("/login", data={"token": ada, "csrf": _csrf(client)})
    hostile = "<script>alert(1)</script>"
    page = client.post("/problems/slotted", data={"csrf": _csrf(client), "v": hostile,
                                                  "sdot": "6"})
    assert page.status_code == 200 and hostile not in page.text
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page.text      # the input's value
    assert "correct (score 1.0): correct (symbolic)" in page.text
    assert "script-src 'self'" in page.headers["content-security-policy"]
    gradebook = client.get("/instructor", headers=_bearer(prof))
    assert hostile not in gradebook.text and "unusable answer" in gradebook.text
    assert '<code class="answer-text">&lt;script&gt;alert(1)&lt;/script&gt;</code>' in \
        gradebook.text


def _csrf(client):
    client.get("/login")
    return client.cookies[CSRF_COOKIE]


def test_preview_shows_the_reading_or_the_error_with_its_column(served):
    client, _, ada, _ = served
    ask = lambda text: client.post("/api/preview", headers=_bearer(ada), json={
        "problem": "slotted", "answer": text}).json()
    assert ask("-36*N.y") == {"latex": r"- 36 \hat{\mathbf{y}}_{N}", "error": None,
                              "column": None}
    assert ask("3*(N.x") == {"latex": None, "column": 3,
                             "error": "'(' is never closed; expected a matching ')'"}
    assert ask("<script>")["column"] == 1


def test_bad_requests_are_refused_with_a_reason(served, problems):
    client, _, ada, _ = served
    post = lambda body, **kw: client.post("/api/check", headers=_bearer(ada), **body, **kw)
    assert post({"content": b"{not json"}).status_code == 400
    assert "nested too deeply" in post({"content": b"[" * 100_000}).json()["error"]
    assert post({"json": {"problem": "nope", "answers": {}}}).json() == {
        "error": "there is no problem named 'nope'"}
    assert post({"json": {"problem": "slotted", "answers": ["v"]}}).status_code == 400
    assert post({"json": {"problem": "slotted", "answers": {"v": 3}}}).json()["error"] == \
        "the answer 'v' is not a text (a JSON string)"
    assert post({"json": {"problem": ".hidden", "answers": {}}}).status_code == 404
    broken = post({"json": {"problem": "ch9/broken", "answers": {}}})
    assert broken.status_code == 500 and "broken.dyn:2:" in broken.json()["error"]
    big = post({"content": b"x" * 300_000})
    assert big.status_code == 413


def test_a_chunked_body_past_the_limit_is_refused(problems, store):
    app = create_app(problems, store, open_access=True, limits=RequestLimits(body_bytes=1000))

    def chunks():
        for _ in range(10):
            yield b"x" * 500
    with client_of(app) as client:
        assert client.post("/api/check", content=chunks(),
                           headers=_bearer(store.issue("ada"))).status_code == 413


def test_each_student_has_a_rate_limit(problems, store):
    app = create_app(problems, store, limits=RequestLimits(check_burst=2, checks_per_second=0.01))
    ada, bob = store.issue("ada"), store.issue("bob")
    body = {"problem": "slotted", "answers": {"sdot": "6"}}
    with client_of(app) as client:
        codes = [client.post("/api/check", json=body, headers=_bearer(ada)).status_code
                 for _ in range(3)]
        refused = client.post("/api/check", json=body, headers=_bearer(ada))
        assert codes == [200, 200, 429] and refused.headers["retry-after"] == "100"
        assert client.post("/api/check", json=body, headers=_bearer(bob)).status_code == 200
    assert len(store.submissions()) == 3


def test_login_attempts_are_limited_per_address(problems, store):
    app = create_app(problems, store, limits=RequestLimits(login_burst=3,
                                                           logins_per_second=0.01))
    with client_of(app) as client:
        csrf = _csrf(client)
        codes = [client.post("/login", data={"token": "guess", "csrf": csrf}).status_code
                 for _ in range(4)]
    assert codes == [401, 401, 401, 429]


def test_a_submission_sent_again_with_its_key_is_stored_once(served):
    client, store, ada, _ = served
    headers = {**_bearer(ada), "Idempotency-Key": "ada-1"}
    body = {"problem": "slotted", "answers": {"sdot": "6"}}
    first = client.post("/api/check", json=body, headers=headers)
    again = client.post("/api/check", json={"problem": "slotted", "answers": {"sdot": "7"}},
                        headers=headers)                     # the key's answers stand
    assert first.headers["x-submission-id"] == again.headers["x-submission-id"]
    assert again.json() == first.json() and len(store.submissions()) == 1


def test_the_gradebook_page_and_its_exports(served):
    client, _, ada, prof = served
    for answers in ({"sdot": "6"}, RIGHT, {"sdot": "=1+1"}):
        client.post("/api/check", json={"problem": "slotted", "answers": answers},
                    headers=_bearer(ada))
    page = client.get("/instructor", headers=_bearer(prof)).text
    assert "<td>ada</td><td>slotted</td><td>1.0</td><td>0.0</td><td>3</td>" in page
    plain = client.get("/instructor/gradebook.csv", headers=_bearer(prof))
    assert plain.headers["content-type"].startswith("text/csv")
    assert plain.text.splitlines()[1].startswith("ada,slotted,1.0,0.0,3,")
    canvas = client.get("/instructor/gradebook.csv?format=canvas", headers=_bearer(prof))
    assert canvas.text.splitlines() == ["Student,ID,SIS User ID,SIS Login ID,Section,slotted",
                                        "Points Possible,,,,,1", "ada,,ada,ada,,1.0"]
    moodle = client.get("/instructor/gradebook.csv?format=moodle", headers=_bearer(prof))
    assert moodle.text.splitlines() == ["Username,slotted", "ada,1.0"]
    assert client.get("/instructor/gradebook.csv?format=xls",
                      headers=_bearer(prof)).status_code == 400


def test_an_open_server_needs_no_token(problems, store):
    with client_of(create_app(problems, store, open_access=True)) as client:
        home = client.get("/")
        assert home.status_code == 200 and 'href="/problems/slotted"' in home.text
        assert "ch9/broken" in home.text and ".hidden" not in home.text
        assert "Example 1.6 -- Slotted guide" in home.text
        page = client.get("/problems/slotted")
        assert 'data-tex="\\operatorname{vel}' in page.text
        assert "Example 1.6 -- Slotted guide" in page.text
        assert client.get("/static/katex/katex.min.js").status_code == 200
        assert client.get("/static/katex/fonts/KaTeX_Main-Regular.woff2").status_code == 200
        assert client.get("/problems/ch9/broken").status_code == 500


def test_a_problem_page_shows_a_finds_moving_frame_and_origin(tmp_path, store):
    """``find a = acc(P, N) via B from O`` is asked on the page as the file writes it (the
    page showed ``acc(P, N)`` alone, where every other output echoes ``via B from O``)."""
    (tmp_path / "carousel.dyn").write_text(
        "frame N\nframe B = rotate(N, z, 3*t)\npoint O\npoint P = O + t*B.x\n"
        "find a = acc(P, N) via B from O in N\nfind v = vel(P, N) in N\n")
    with client_of(create_app(tmp_path, store, open_access=True)) as client:
        page = client.get("/problems/carousel").text
    assert (r'data-tex="\operatorname{acc}\left(P, N\right)\ \text{via }B\text{ from }O"'
            in page)
    assert r'data-tex="\operatorname{vel}\left(P, N\right)"' in page
