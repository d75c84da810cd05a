// The problem page: KaTeX for the results asked and the previews, the live preview as
// the student types, and the check. Answers and feedback are only ever set as text.
"use strict";

const csrf = document.querySelector('meta[name="csrf"]').content;

function tex(element, source) {
  try {
    katex.render(source, element, {throwOnError: false, trust: false, maxSize: 20,
                                   maxExpand: 1000});
  } catch (error) {
    element.textContent = source;
  }
}

async function post(url, body) {
  const response = await fetch(url, {
    method: "POST", credentials: "same-origin",
    headers: {"Content-Type": "application/json", "X-CSRF-Token": csrf},
    body: JSON.stringify(body),
  });
  const data = await response.json().catch(() => ({error: response.statusText}));
  if (!response.ok) throw new Error(data.error || response.statusText);
  return data;
}

function showError(element, text, message, column) {
  element.classList.add("error");
  if (column) {
    element.textContent = `column ${column}: ${message}\n${text}\n${" ".repeat(column - 1)}^`;
  } else {
    element.textContent = message;
  }
}

function watch(input, problem) {
  const shown = input.parentElement.querySelector(".preview");
  let timer = null, asked = 0;
  input.addEventListener("input", () => {
    clearTimeout(timer);
    timer = setTimeout(async () => {
      const text = input.value, mine = ++asked;
      if (!text.trim()) { shown.textContent = ""; shown.classList.remove("error"); return; }
      try {
        const answer = await post("/api/preview", {problem, answer: text});
        if (mine !== asked) return;                      // a later keystroke has its own
        shown.classList.remove("error");
        if (answer.latex !== null) tex(shown, answer.latex);
        else showError(shown, text, answer.error, answer.column);
      } catch (error) {
        if (mine === asked) showError(shown, text, error.message, null);
      }
    }, 250);
  });
}

function report(form, data) {
  for (const result of data.results) {
    const find = [...form.querySelectorAll(".find")].find(f => f.dataset.name === result.name);
    if (!find) continue;
    const element = find.querySelector(".result");
    element.className = "result " + (result.correct ? "correct" : "wrong");
    element.textContent = `${result.correct ? "correct" : "wrong"} (score ${result.score}): ${result.feedback}`;
  }
  form.querySelector("#score").textContent = `score: ${data.score}`;
}

document.addEventListener("DOMContentLoaded", () => {
  document.querySelectorAll("[data-tex]").forEach(e => tex(e, e.dataset.tex));
  document.querySelectorAll(".math-text").forEach(e => renderMathInElement(e, {
    delimiters: [{left: "$$", right: "$$", display: true}, {left: "$", right: "$", display: false}],
    throwOnError: false, trust: false}));
  const problem = document.body.dataset.problem;
  const form = document.getElementById("answers");
  if (!problem || !form) return;
  form.querySelectorAll("input.answer").forEach(input => watch(input, problem));
  form.addEventListener("submit", async event => {
    event.preventDefault();
    const answers = {};
    form.querySelectorAll("input.answer").forEach(i => { answers[i.dataset.name] = i.value; });
    const score = form.querySelector("#score");
    score.textContent = "checking...";
    try {
      report(form, await post("/api/check", {problem, answers}));
    } catch (error) {
      score.textContent = error.message;
    }
  });
});
