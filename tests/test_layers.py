"""The package's layering, as docs/design.md ("Layers") states it: every import between two
packages of pcdem_cli goes to a strictly lower layer (so there is no cycle between packages),
every package has a layer, and importing the config neither imports the engine nor changes
the environment."""

import ast
import json
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "pcdem_cli"
DESIGN = ROOT / "docs" / "design.md"


def layers() -> dict[str, int]:
    """{package or top-level module: layer} from the table of docs/design.md."""
    out = {}
    for line in DESIGN.read_text(encoding="utf-8").splitlines():
        row = re.match(r"^\| (\d+) \| (.*?) \|", line)
        if row:
            for name in re.findall(r"`([a-z_]+)`", row.group(2)):
                out[name] = int(row.group(1))
    return out


def _top(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def imports() -> list[tuple[str, str, int]]:
    """(importing module file, imported pcdem_cli package, line) of every import, also those
    inside functions."""
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        package = path.relative_to(ROOT).parts[:-1]  # the package a relative import starts in
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = list(package[: len(package) - node.level + 1])
                    module = ".".join(base + ([node.module] if node.module else []))
                else:
                    module = node.module or ""
                # "from . import x" names a module of that package
                targets = [module] + ([f"{module}.{a.name}" for a in node.names]
                                      if not node.module or node.level else [])
            for target in targets:
                if target.startswith("pcdem_cli"):
                    found.append((str(path.relative_to(ROOT)), target, node.lineno))
    return found


def _package_of(path: str) -> str:
    """The package (or top-level module) of pcdem_cli a file belongs to."""
    return Path(path).with_suffix("").parts[1]


def test_every_package_has_a_layer():
    table = layers()
    names = {p.name for p in PACKAGE.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    names |= {p.stem for p in PACKAGE.glob("*.py")}
    assert names - set(table) == set(), "add these to the table of docs/design.md"
    assert set(table) - names == set(), "the table of docs/design.md names what is not there"


def test_imports_between_packages_only_go_down():
    table = layers()
    wrong = []
    for path, target, line in imports():
        source, dest = _package_of(path), _top(target)
        if dest not in table:  # "from pcdem_cli import x" of a name, not a package
            continue
        if source != dest and table[dest] >= table[source]:
            wrong.append(f"{path}:{line}: {source} (layer {table[source]}) imports {target} "
                         f"(layer {table[dest]})")
    assert not wrong, "\n".join(wrong)


def test_importing_the_config_leaves_the_engine_and_the_environment_alone():
    probe = ("import json, os, sys; before = dict(os.environ); import pcdem_cli.config; "
             "print(json.dumps({'engine': sorted(m for m in sys.modules "
             "if m.startswith('pcdem_cli.engine')), 'environ_changed': "
             "sorted(set(os.environ.items()) ^ set(before.items()))}))")
    done = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True,
                          text=True, timeout=120, check=True)
    result = json.loads(done.stdout)
    assert result == {"engine": [], "environ_changed": []}
