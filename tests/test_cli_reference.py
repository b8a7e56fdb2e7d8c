"""The command-line reference of the documentation is written from the typer app and lists every command
and every option (docs/_ext/cli_reference.py, the page docs/cli-reference.rst)."""

from __future__ import annotations

import re
import sys

import pytest
from _docs import DOCS, page

sys.path.insert(0, str(DOCS / "_ext"))
import cli_reference  # noqa: E402


@pytest.fixture(scope="module")
def reference():
    root = cli_reference.app_command()
    return root, cli_reference.reference_rst(root)


def sections(text):
    """``{label: the text from that label to the next}`` of the generated reference."""
    parts = re.split(r"^\.\. _(cli-[\w-]+):$", text, flags=re.M)
    return dict(zip(parts[1::2], parts[2::2]))


def named(flag, text):
    return re.search(rf"(?<![\w-]){re.escape(flag)}(?![\w-])", text) is not None


def unlisted(root, text):
    """The commands, arguments and options of ``root`` that the reference ``text`` does not list, and the
    number of options checked."""
    by_label = sections(text)
    gone, n_options = [], 0
    for path, command in cli_reference.commands(root):
        name = " ".join(path)
        body = by_label.get(cli_reference.label(path), "")
        if not body.lstrip().startswith(name + "\n"):
            gone.append(name)
            continue
        for param in cli_reference.parameters(command):
            if param.param_type_name == "option":
                n_options += 1
                flags = list(param.opts) + list(getattr(param, "secondary_opts", []))
                gone += [f"{name} {f}" for f in flags if not named(f, body)]
            elif not re.search(rf"``{re.escape(param.name)}(\.\.\.)? ", body):  # "solutions..." takes several
                gone.append(f"{name} {param.name}")
    return gone, n_options


def test_every_command_and_option_is_in_the_reference(reference):
    root, text = reference
    found = list(cli_reference.commands(root))
    names = {" ".join(path) for path, _ in found}
    assert len(found) == len(names) >= 19  # measured: shiproll, 13 commands, the identify group and its 4 commands
    assert {"shiproll simulate", "shiproll hull", "shiproll identify decay", "shiproll sgisc"} <= names
    gone, n_options = unlisted(root, text)
    assert gone == []
    assert n_options > 150  # measured: 196 options over all commands
    # the check sees a dropped option and a dropped command
    assert unlisted(root, text.replace("``--kxx <float>``", "``--k <float>``"))[0] == ["shiproll hull --kxx"]
    cut = re.sub(r"^\.\. _cli-shiproll-tank:$", "", text, flags=re.M)
    assert unlisted(root, cut)[0] == ["shiproll tank"]


def test_a_group_lists_its_commands(reference):
    _, text = reference
    ident = sections(text)["cli-shiproll-identify"]
    for sub in ("decay", "waves", "restitution", "forced"):
        assert f":ref:`shiproll identify {sub} <cli-shiproll-identify-{sub}>`" in ident


def test_help_text_is_escaped_for_restructuredtext():
    assert cli_reference._escape("omega_n at *peak* | `x`") == r"omega\_n at \*peak\* \| \`x\`"
    assert cli_reference._escape("- a dash first") == r"\- a dash first"
    assert cli_reference._paragraphs("one\ntwo\n\n\bthree") == ["one two", "three"]


def test_the_pages_link_the_reference():
    assert "{doc}`command-line reference <cli-reference>`" in page("cli.md")
    assert re.search(r"^cli-reference$", page("index.md"), re.M)
    assert ".. shiproll-cli-reference::" in (DOCS / "cli-reference.rst").read_text()
    assert '"cli_reference"' in (DOCS / "conf.py").read_text()


def test_the_reference_builds_without_warnings(tmp_path):
    """The directive through Sphinx itself (warnings as errors), on a one-page site."""
    from sphinx.application import Sphinx

    src = tmp_path / "src"
    src.mkdir()
    (src / "conf.py").write_text(f"import sys\nsys.path.insert(0, {str(DOCS / '_ext')!r})\n"
                                 "extensions = ['cli_reference']\n")
    (src / "index.rst").write_text("Reference\n=========\n\n.. shiproll-cli-reference::\n")
    app = Sphinx(str(src), str(src), str(tmp_path / "out"), str(tmp_path / "doctrees"), "text",
                 status=None, warning=None, warningiserror=True, freshenv=True)
    app.build()
    out = (tmp_path / "out" / "index.txt").read_text()
    assert "shiproll identify decay" in out and "--kg <float>" in out and "omega_n" in out
