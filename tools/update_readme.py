"""Rewrite the README's key table (between the `<!-- keys -->` markers) from the schema.

    .venv/bin/python tools/update_readme.py
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from parsph.config import docs_table  # noqa: E402

readme = ROOT / "README.md"
text = readme.read_text()
new = re.sub(r"<!-- keys -->.*?<!-- /keys -->",
             lambda _: "<!-- keys -->\n" + docs_table().strip() + "\n<!-- /keys -->", text, flags=re.S)
readme.write_text(new)
print("README key table", "updated" if new != text else "already current")
