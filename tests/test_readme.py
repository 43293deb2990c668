"""The README stays true: its key table is the schema's, its example is the default case."""
from parsph.config import docs_table

from .conftest import ROOT


def test_readme_documents_every_key():
    assert docs_table().strip() in (ROOT / "README.md").read_text()


def test_readme_shows_the_default_case_and_two_commands():
    text = (ROOT / "README.md").read_text()
    assert (ROOT / "cases" / "dam_break_2d.yaml").read_text().strip() in text
    first_block = text.split("    make run", 1)
    assert len(first_block) == 2 and "    make test" in first_block[1][:300]
