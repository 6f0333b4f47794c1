"""The documentation against the code (run by ctest as python.docs): docs/configuration.md's
key table is what the binary prints (`tribosph config --markdown`; scripts/update-docs.sh
rewrites it), every relative link of every Markdown file resolves to a file and, with an
#anchor, to a heading of it, and the README stays short with its two quick-start commands."""
import os
import re
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("TRIBOSPH_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = Path(os.environ.get("TRIBOSPH_BINARY", SOURCE / "build" / "tribosph"))
MARKDOWN = sorted([*SOURCE.glob("*.md"), *(SOURCE / "docs").glob("*.md")])
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation but - and _ dropped, spaces to -."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    text = re.sub(r"(?s)```.*?```", "", path.read_text())
    return {slug(m.group(1)) for m in re.finditer(r"(?m)^#{1,6} (.+)$", text)}


def test_configuration_table_is_the_binarys():
    table = subprocess.run([str(BINARY), "config", "--markdown"], check=True,
                           capture_output=True, text=True).stdout.rstrip("\n")
    text = (SOURCE / "docs" / "configuration.md").read_text()
    generated = re.search(r"(?s)<!-- BEGIN generated[^\n]*\n(.*?)\n<!-- END generated", text)
    assert generated, "docs/configuration.md lost its generated block"
    assert generated.group(1) == table, "docs/configuration.md differs from " \
        "`tribosph config --markdown`: run scripts/update-docs.sh"


@pytest.mark.parametrize("path", MARKDOWN, ids=lambda p: str(p.relative_to(SOURCE)))
def test_every_relative_link_resolves(path):
    text = re.sub(r"(?s)```.*?```", "", path.read_text())
    broken = []
    for target in LINK.findall(text):
        if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
            continue
        file, _, anchor = target.partition("#")
        dest = (path.parent / file).resolve() if file else path
        if not dest.exists():
            broken.append(f"{target}: no file {dest}")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            broken.append(f"{target}: no heading #{anchor} in {dest.name}")
    assert not broken, f"{path.name}: " + "; ".join(broken)


def test_readme_is_short_and_keeps_its_quick_start():
    readme = (SOURCE / "README.md").read_text()
    assert len(readme.splitlines()) <= 250
    assert re.search(r"(?m)^make run +#", readme) and re.search(r"(?m)^make test +#", readme)
