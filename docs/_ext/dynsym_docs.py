"""Sphinx directives of dynsym's documentation, made from the code itself so that the pages
cannot drift from it.

``{dynsym-help} derive`` -- the ``--help`` of a ``dynsym`` command (or of ``dynsym`` itself
without an argument), as a literal block.

``{dynsym-gallery}`` -- every bundled example (``dynsym examples``): its title, its
statement and its source, one section each.
"""

from __future__ import annotations

from docutils import nodes
from docutils.parsers.rst import directives
from pygments.lexer import RegexLexer, words
from pygments.token import Comment, Keyword, Name, Number, Operator, Punctuation, Text
from sphinx.util.docutils import SphinxDirective

#: The DSL's statement keywords, highlighted in ``dyn`` code blocks.
STATEMENTS = ("constants", "coordinates", "functions", "frame", "point", "find", "solve",
              "instant", "particle", "body", "gravity", "force", "torque", "spring",
              "damper", "torsion_spring", "drag", "potential", "constraint", "rolls", "eom",
              "initial", "impact", "check", "speeds", "origin", "in", "at", "via", "from",
              "where", "on", "mass", "center", "inertia")


class DynLexer(RegexLexer):
    """Pygments lexer of dynsym's DSL (``.dyn`` files)."""

    name = "dyn"
    aliases = ["dyn"]
    tokens = {"root": [
        (r"#.*$", Comment.Single),
        (words(STATEMENTS, prefix=r"\b", suffix=r"\b"), Keyword),
        (r"\d+(\.\d*)?([eE][+-]?\d+)?", Number),
        (r"[A-Za-z_][A-Za-z0-9_]*'*", Name),
        (r"[-+*/^=<>!]+", Operator),
        (r"[()\[\],.:]", Punctuation),
        (r"\s+", Text),
        (r".", Text),
    ]}


class CommandHelp(SphinxDirective):
    """The help text of ``dynsym [COMMAND]``."""

    optional_arguments = 1

    def run(self):
        import os

        from dynsym.cli import _parser

        parser = _parser()
        if self.arguments:
            parser = parser._subparsers._group_actions[0].choices[self.arguments[0]]
        columns = os.environ.get("COLUMNS")
        os.environ["COLUMNS"] = "88"          # argparse wraps to the terminal's width
        try:
            text = parser.format_help()
        finally:
            if columns is None:
                del os.environ["COLUMNS"]
            else:
                os.environ["COLUMNS"] = columns
        return [nodes.literal_block(text, text, language="text")]


class Gallery(SphinxDirective):
    """One section per bundled example."""

    option_spec = {"under": directives.unchanged}

    def run(self):
        from dynsym import bundled
        from dynsym.output.statement import statement

        out = []
        under = self.options.get("under", "")
        for example in bundled.examples():
            if not example.name.startswith(under):
                continue
            source = example.path.read_text(encoding="utf-8")
            title, paragraphs = statement(source)
            section = nodes.section(ids=[nodes.make_id(f"example-{example.name}")])
            section += nodes.title(text=title)
            command = f"dynsym examples {example.name} -o . && dynsym derive {example.name}.dyn"
            section += nodes.paragraph(text=f"{example.name} -- try it: ")
            section[-1] += nodes.literal(text=command)
            section += [nodes.paragraph(text=p) for p in paragraphs]
            section += nodes.literal_block(source, source, language="text")
            out.append(section)
        return out


def setup(app):
    app.add_lexer("dyn", DynLexer)
    app.add_directive("dynsym-help", CommandHelp)
    app.add_directive("dynsym-gallery", Gallery)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
