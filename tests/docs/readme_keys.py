"""Every key the models in models/ take is documented in the README: runs `blastfdem run MODEL
--keys` (the readers' own catalogue: each key they ask for, with its default, range and unit) on
each model and looks for each key's name, in backticks, in README.md. A key these models' readers
take and the README does not name fails here (keys of blocks no model in models/ writes are not
read, so not checked: a model of each kind keeps the check wide).

Where the README has a table row for the key (`| key | unit | default | range | meaning |`, the
key's path built from the section's block), the row must also agree with the catalogue: the same
unit; a numeric default that is the reader's; a range that is the reader's ("> 0" for (0, inf),
">= 0" for [0, inf), an interval as written, every choice named).

    python3 readme_keys.py BLASTFDEM SOURCE_DIR
"""
import glob
import os
import re
import subprocess
import sys


def numbers(text):
    return [float(x) for x in re.findall(r"(?<![A-Za-z_^(])-?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![A-Za-z_])", text)]


def _columns(line):
    """The fields of a --keys line (key, value, default, allowed, unit): two spaces apart."""
    fields = re.split(r"\s{2,}", line.strip())
    if len(fields) < 4:
        return None
    return tuple(fields[:5]) if len(fields) >= 5 else (*fields, "")


def table_rows(readme):
    """(path without list indices) -> (unit, default, range) of every key row of the README's tables."""
    rows = {}
    block = ""
    prefix = ""
    for line in readme.splitlines():
        heading = re.match(r"^(#+) (.*)", line)
        if heading:
            title = heading.group(2)
            names = re.findall(r"`([a-z_]+)(?:\[\])?`", title)
            block = names[0] if heading.group(1) == "###" and len(names) == 1 else ""
            prefix = ""
            continue
        if line.startswith("| key"):
            under = re.search(r"key under `([a-z_]+)`", line)
            prefix = under.group(1) if under else block
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("| `") else []
        if len(cells) < 4:
            continue
        for key in re.findall(r"`([^`]+)`", cells[0]):
            path = key.replace("[]", "")
            if "." not in path and prefix:
                path = f"{prefix}.{path}"
            elif prefix and not path.startswith(prefix.split(".")[0] + ".") and "." in path and prefix == "solid":
                path = f"solid.{path}"
            rows[path] = (cells[1], cells[2], cells[3])
    return rows


def same_interval(allowed, readme_range):
    """Whether the README's range states the reader's `allowed` (None: nothing to compare)."""
    if allowed in ("text", "", "true | false") or re.search(r"[a-z_]+\s*[/*]|end_time", readme_range):
        return None  # a range written as an expression of other keys is not compared
    if allowed == "(-inf, inf)":
        return "any" in readme_range or "(-inf, inf)" in readme_range
    match = re.match(r"^([\[(])(\S+), (\S+)([\])])$", allowed)
    if not match:
        return None
    low, high = float(match.group(2)), float(match.group(3))
    if high == float("inf"):
        bound = re.search(r"(>=?) (-?[\d.e+-]+)", readme_range)
        if bound and float(bound.group(2)) == low and (bound.group(1) == ">=") == (match.group(1) == "["):
            return True
    for written in re.finditer(r"([\[(])(-?[\d.e+-]+|-inf), (-?[\d.e+-]+|inf)([\])])", readme_range):
        if (written.group(1), written.group(4)) == (match.group(1), match.group(4)) and \
                float(written.group(2)) == low and float(written.group(3)) == high:
            return True
    return False


def disagreement(entry, row):
    """Why the README row disagrees with the reader's catalogue entry, or None."""
    _, value, fallback, allowed, unit = entry
    readme_unit, readme_default, readme_range = row
    if unit and unit != readme_unit and not (unit == "1" and readme_unit in ("steps", "macro steps")):
        return f"unit '{readme_unit}', the reader's '{unit}'"
    # A default written as an expression of other keys ("end_time / 1000") is not compared.
    given = [] if re.search(r"[a-z_]+\s*[/*]", readme_default) else numbers(readme_default)
    if fallback not in ("(none)", "''") and given and re.fullmatch(r"-?[\d.e+-]+", fallback):
        if not any(abs(g - float(fallback)) <= 1e-12 * max(1.0, abs(g)) for g in given):
            return f"default '{readme_default}', the reader's {fallback}"
    if "|" in allowed and allowed != "true | false":
        choices = [c.strip() for c in allowed.split("|")]
        missing = [c for c in choices if f"`{c}`" not in readme_range]
        if missing:
            return f"range '{readme_range}' does not name {', '.join(missing)}"
        return None
    if same_interval(allowed, readme_range) is False:
        return f"range '{readme_range}', the reader's {allowed}"
    return None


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
    rows = table_rows(tables)
    missing = {}
    wrong = {}
    count = 0
    compared = 0
    for model in models:
        done = subprocess.run([executable, "run", model, "--keys"], capture_output=True, text=True, timeout=300)
        if done.returncode != 0:
            print(f"readme_keys: {model}: exit {done.returncode}: {done.stderr.strip()}")
            return 1
        for line in done.stdout.splitlines()[1:]:
            path = line.split()[0]
            entry = _columns(line)
            key = re.sub(r"\[\d+\]", "", path).split(".")[-1]
            count += 1
            if key not in names:
                missing.setdefault(key, []).append(f"{os.path.relpath(model, source)}: {path}")
            bare = re.sub(r"\.\d+(?=\.|$)", "", path)
            if entry is not None and bare in rows:
                compared += 1
                why = disagreement(entry, rows[bare])
                if why:
                    wrong.setdefault(bare, why)
    print(f"readme_keys: {count} keys of {len(models)} models, {compared} compared with their table row")
    if missing:
        print(f"readme_keys: {len(missing)} keys the README does not name:")
        for key, where in sorted(missing.items()):
            print(f"  `{key}` ({where[0]}{', ...' if len(where) > 1 else ''})")
        return 1
    if wrong:
        print(f"readme_keys: {len(wrong)} table rows disagree with the readers:")
        for path, why in sorted(wrong.items()):
            print(f"  `{path}`: {why}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
