"""The command-line reference, generated from the typer app when the documentation is built.

``.. shiproll-cli-reference::`` in a page walks :data:`shiproll.cli.app` (as click sees it, through
``typer.main.get_command``) and writes one section per command: its help, its usage line, its arguments
and its options as ``shiproll COMMAND --help`` prints them (type, default, whether required). The reference
therefore lists every command and option the installed package has, with no copy to keep in step.
"""

from __future__ import annotations

import re

ROOT = "shiproll"
_ADORNMENT = "-~^\""


def _escape(text: str) -> str:
    """Plain text as reStructuredText: the inline markup characters escaped, a leading list marker too."""
    text = re.sub(r"([\\*`|_])", r"\\\1", text)
    if re.match(r"[-+#]\s|\d+[.)]\s", text):
        text = "\\" + text
    return text


def _paragraphs(text: str | None) -> list[str]:
    """A click help text as paragraphs of one line each (click's ``\\b`` no-wrap markers dropped)."""
    if not text:
        return []
    text = text.replace("\b", "")
    return [" ".join(p.split()) for p in re.split(r"\n\s*\n", text.strip()) if p.strip()]


def label(path: list[str]) -> str:
    """The reference target of a command, e.g. ``cli-shiproll-identify-decay``."""
    return "cli-" + "-".join(path)


def _is_group(command) -> bool:
    return hasattr(command, "list_commands")  # typer carries its own copy of click: no isinstance


def _new_context(command, info_name, parent=None):
    return command.context_class(command, info_name=info_name, parent=parent)


def commands(command, path: list[str] | None = None):
    """``(path, command)`` for the command and every command under it, in the order ``--help`` lists them."""
    path = path or [ROOT]
    yield path, command
    if _is_group(command):
        ctx = _new_context(command, " ".join(path))
        for name in command.list_commands(ctx):
            sub = command.get_command(ctx, name)
            if sub is not None and not sub.hidden:
                yield from commands(sub, path + [name])


def parameters(command) -> list:
    """The arguments and options ``--help`` shows for a command (hidden ones left out)."""
    return [p for p in command.params if not getattr(p, "hidden", False)]


def _context(path: list[str], root):
    ctx = _new_context(root, ROOT)
    cmd = root
    for name in path[1:]:
        cmd = cmd.get_command(ctx, name)
        ctx = _new_context(cmd, name, ctx)
    return ctx


def _records(command, ctx, kind: str) -> list[tuple[str, str]]:
    out = []
    for p in parameters(command):
        if p.param_type_name != kind:
            continue
        rec = p.get_help_record(ctx)
        if rec is None:  # a plain click argument has no help record
            rec = (p.make_metavar(ctx) if hasattr(p, "make_metavar") else p.name, "")
        out.append(rec)
    return out


def reference_rst(root) -> str:
    """The reference of ``root`` and every command under it, as reStructuredText."""
    lines: list[str] = []
    for path, command in commands(root):
        ctx = _context(path, root)
        title = " ".join(path)
        lines += [f".. _{label(path)}:", "", title, _ADORNMENT[min(len(path) - 1, len(_ADORNMENT) - 1)] * len(title), ""]
        for para in _paragraphs(command.help):
            lines += [_escape(para), ""]
        lines += ["::", "", "   " + command.get_usage(ctx).strip(), ""]
        if _is_group(command):
            subs = [(n, c) for n, c in commands(command, path) if len(n) == len(path) + 1]
            if subs:
                lines += ["Commands:", ""]
                for sub_path, sub in subs:
                    short = sub.short_help or next(iter(_paragraphs(sub.help)), "")
                    lines.append(f"* :ref:`{' '.join(sub_path)} <{label(sub_path)}>`" + (f": {_escape(short)}" if short else ""))
                lines.append("")
        for heading, kind in (("Arguments", "argument"), ("Options", "option")):
            records = _records(command, ctx, kind)
            if not records:
                continue
            lines += [f"{heading}:", ""]
            for term, text in records:
                lines += [f"``{term}``", f"   {_escape(' '.join(text.split())) if text else '(no description)'}", ""]
        lines += ["Every command also takes ``--help``, which prints this text.", ""] if len(path) == 1 else []
    return "\n".join(lines)


def app_command():
    """The package's typer app as a click command."""
    from typer.main import get_command

    from shiproll.cli import app

    return get_command(app)


def setup(app):
    from docutils.parsers.rst import Directive
    from docutils.statemachine import StringList
    from sphinx.util.nodes import nested_parse_with_titles
    from docutils import nodes

    class CliReference(Directive):
        has_content = False

        def run(self):
            node = nodes.section()
            node.document = self.state.document
            nested_parse_with_titles(self.state, StringList(reference_rst(app_command()).splitlines(), "cli-reference"), node)
            return node.children

    app.add_directive("shiproll-cli-reference", CliReference)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
