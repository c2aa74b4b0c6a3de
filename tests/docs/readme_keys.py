"""Every key the models in models/ take is documented in the README: runs `blastfdem run MODEL
--keys` (the readers' own catalogue: each key they ask for, with its default and range) on each
model and looks for each key's name, in backticks, in README.md. A key these models' readers take
and the README does not name fails here (keys of blocks no model in models/ writes are not read,
so not checked: a model of each kind keeps the check wide).

    python3 readme_keys.py BLASTFDEM SOURCE_DIR
"""
import glob
import os
import re
import subprocess
import sys


def main():
    executable, source = sys.argv[1], sys.argv[2]
    with open(os.path.join(source, "README.md")) as f:
        readme = f.read()
    # Inline code spans (fenced blocks are examples, not the tables: their fences would pair up
    # the backticks wrongly).
    tables = re.sub(r"```.*?```", "", readme, flags=re.S)
    documented = set(re.findall(r"`([^`\n]+)`", tables))
    # A backticked phrase may hold several names ("`length` (m, > 0)", "`mesh.rectangle`"):
    names = set()
    for phrase in documented:
        names.update(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", phrase))
    models = sorted(glob.glob(os.path.join(source, "models", "*.yaml")) +
                    glob.glob(os.path.join(source, "models", "solid", "*.yaml")))
    missing = {}
    count = 0
    for model in models:
        done = subprocess.run([executable, "run", model, "--keys"], capture_output=True, text=True, timeout=300)
        if done.returncode != 0:
            print(f"readme_keys: {model}: exit {done.returncode}: {done.stderr.strip()}")
            return 1
        for line in done.stdout.splitlines()[1:]:
            path = line.split()[0]
            key = re.sub(r"\[\d+\]", "", path).split(".")[-1]
            count += 1
            if key not in names:
                missing.setdefault(key, []).append(f"{os.path.relpath(model, source)}: {path}")
    print(f"readme_keys: {count} keys of {len(models)} models")
    if missing:
        print(f"readme_keys: {len(missing)} keys the README does not name:")
        for key, where in sorted(missing.items()):
            print(f"  `{key}` ({where[0]}{', ...' if len(where) > 1 else ''})")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
