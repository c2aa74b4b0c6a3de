"""Fuzz test of the input side: mutants of every model in models/ and of calibration files, each run
with `blastfdem run` (or `calibrate`). Every mutant must end with exit status 0, 1 or 2, never by a
signal and never past its time limit; exit 2 must name the mutant file and a line; exit 0 must
have written a history whose every number is finite; exit 1 must say why.

    python3 fuzz_inputs.py BLASTFDEM SOURCE_DIR [--cases N] [--seed S] [--jobs J] [--keep DIR]

The mutations are line and byte edits a user's editor or a script can make: a line deleted,
duplicated or moved, a number replaced by 0, -1, huge, tiny, nan, inf or a word, a key misspelt,
an indentation changed, the file truncated, binary bytes inserted, deep nesting, an alias bomb.
A fixed seed makes the cases the same on every machine.
"""
import argparse
import concurrent.futures
import math
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading

# The bases: each model shortened so that an accepted mutant runs in about a second. (path under
# the source tree, replacements applied before mutating, share of the cases)
MODEL_BASES = [
    ("models/vessel-blowdown.yaml", {}, 3),
    ("models/example1-anfo-tube.yaml", {}, 2),
    ("models/example2-projectile.yaml", {}, 2),
    ("models/tapered-vent.yaml", {}, 2),
    ("models/example3-borehole.yaml", {}, 2),
    ("models/solid/example3-block.yaml", {"end_time": "1.0e-5"}, 1),
    ("models/example3-coupled.yaml", {"end_time": "2.0e-6"}, 1),
]
# A calibration gets a wall-clock bound of its own (max_seconds): it stops its search and kills a
# model run past it; it prints no progress a hung one could be told from.
CALIBRATION_BASES = [
    ("validation/calibration/twin/vessel-twin-bobyqa.yaml", {"max_evaluations": "3", "max_seconds": "10"}, 1),
]

REPLACEMENTS = ["0", "-1", "1e300", "-1e300", "1e-300", "nan", ".nan", "inf", "-.inf", "abc", "2147483648",
                "1.5", "''", "[]", "{}", "~", "true", "0x10", "1e5"]
NUMBER = re.compile(r"(?<![\w.])-?\d+(\.\d*)?([eE][-+]?\d+)?(?![\w.])")
PROGRESS = re.compile(r"t = ([-+0-9.eE]+) s \(")
TIME_LIMIT = 30.0  # s per mutant: an accepted one runs in about a second, unless it asks for a long run


def shorten(text, replacements):
    for key, value in replacements.items():
        text, count = re.subn(rf"^(\s*{key}:\s*)[^\s#]+", rf"\g<1>{value}", text, count=1, flags=re.M)
        if count != 1:
            raise SystemExit(f"fuzz: the base has no '{key}:' to shorten")
    return text


def mutate(text, rng):
    lines = text.split("\n")
    kind = rng.choice(["delete", "duplicate", "move", "number", "number", "number", "misspell", "indent",
                       "truncate", "binary", "nesting", "alias", "swap-values"])
    body = [i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith("#")]
    i = rng.choice(body)
    if kind == "delete":
        del lines[i]
    elif kind == "duplicate":
        lines.insert(i, lines[i])
    elif kind == "move":
        line = lines.pop(i)
        lines.insert(rng.randrange(len(lines) + 1), line)
    elif kind == "number":
        numbered = [k for k in body if NUMBER.search(lines[k].split("#")[0]) and
                    not lines[k].lstrip().startswith(("title:", "description:"))]
        if numbered:
            k = rng.choice(numbered)
            matches = list(NUMBER.finditer(lines[k].split("#")[0]))
            m = rng.choice(matches)
            lines[k] = lines[k][:m.start()] + rng.choice(REPLACEMENTS) + lines[k][m.end():]
    elif kind == "misspell":
        m = re.match(r"^(\s*-?\s*)(\w+)(:.*)$", lines[i])
        if m and len(m.group(2)) > 1:
            key = list(m.group(2))
            j = rng.randrange(len(key))
            key[j] = rng.choice("xqz_")
            lines[i] = m.group(1) + "".join(key) + m.group(3)
    elif kind == "indent":
        lines[i] = (" " * rng.choice([1, 2, 3, 5])) + lines[i] if rng.random() < 0.5 else lines[i].lstrip()
    elif kind == "truncate":
        joined = "\n".join(lines)
        return joined[:rng.randrange(len(joined))], kind
    elif kind == "binary":
        joined = "\n".join(lines).encode()
        at = rng.randrange(len(joined))
        noise = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 16)))
        return joined[:at] + noise + joined[at:], kind
    elif kind == "nesting":
        depth = rng.choice([100, 10000, 100000])
        lines.append("deep: " + "[" * depth + "1" + "]" * depth)
    elif kind == "alias":
        lines.append("bomb0: &b0 [x, x, x, x, x, x, x, x, x, x]")
        for level in range(1, 9):
            lines.append(f"bomb{level}: &b{level} [" + ", ".join([f"*b{level - 1}"] * 10) + "]")
    elif kind == "swap-values":
        j = rng.choice(body)
        a, b = lines[i].split(":", 1), lines[j].split(":", 1)
        if len(a) == 2 and len(b) == 2:
            lines[i], lines[j] = a[0] + ":" + b[1], b[0] + ":" + a[1]
    return "\n".join(lines), kind


# The netCDF-C and HDF5 libraries under netCDF4 are not thread-safe: two cases' histories opened at
# once from the pool's threads could read as "Unknown file format". One at a time.
NETCDF_LOCK = threading.Lock()


def finite_history(path):
    import netCDF4  # only for accepted mutants
    with NETCDF_LOCK, netCDF4.Dataset(path) as data:
        for name, variable in data.variables.items():
            if variable.dtype.kind != "f":
                continue
            values = variable[:]
            values = values.filled(0.0) if hasattr(values, "filled") else values
            if not all(math.isfinite(float(v)) for v in values.flat):
                return f"variable '{name}' holds a non-finite value"
    return ""


def run_case(case):
    number, executable, mutant, command, kind, base = case
    out = mutant + ".out"
    args = [executable, command, mutant, "-o", out] + (["--no-plot", "--jobs", "1"] if command == "calibrate" else [])
    # In a session of its own, so that a calibration's model runs go with it when it is stopped.
    process = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               start_new_session=True)
    try:
        stdout, stderr_bytes = process.communicate(timeout=TIME_LIMIT)
        done = subprocess.CompletedProcess(args, process.returncode, stdout, stderr_bytes)
    except subprocess.TimeoutExpired as timeout:
        os.killpg(process.pid, signal.SIGKILL)
        timeout.stderr = (timeout.stderr or b"") + process.communicate()[1]
        # A valid model may ask for a long run (end_time mutated to 264 s): not a hang while its
        # progress, printed on wall-clock time, still moves on. Silence or a standstill is one.
        shutil.rmtree(out, ignore_errors=True)
        times = [float(t) for t in PROGRESS.findall((timeout.stderr or b"").decode(errors="replace"))]
        if len(times) >= 2 and times[-1] > times[-2]:
            return number, base, kind, "", f"long: stopped at the limit, progress at t = {times[-1]:.4g} s"
        return number, base, kind, f"still running after {TIME_LIMIT:.0f} s without progress", ""
    stderr = done.stderr.decode(errors="replace")
    name = os.path.basename(mutant)
    problem = ""
    if done.returncode < 0:
        problem = f"killed by signal {-done.returncode}"
    elif done.returncode not in (0, 1, 2):
        problem = f"exit status {done.returncode}"
    elif done.returncode == 2 and not re.search(re.escape(name) + r":\d+", stderr):
        problem = "exit 2 without the file and a line in its message"
    elif done.returncode == 1 and not stderr.strip():
        problem = "exit 1 without a message"
    elif done.returncode == 0:
        written = [os.path.join(root, f) for root, _, files in os.walk(out) for f in files]
        if re.search(r"\bnan\b|\binf\b", done.stdout.decode(errors="replace") + stderr, re.I):
            problem = "a non-finite number in the printed summary"
        elif command == "calibrate":
            tables = [f for f in written if f.endswith((".csv", ".yaml"))]
            if not tables:
                problem = "exit 0 without the calibration's tables"
            for table in tables:
                with open(table, errors="replace") as f:
                    if re.search(r"\bnan\b|\binf\b", f.read(), re.I):
                        problem = problem or f"a non-finite number in {os.path.basename(table)}"
        else:
            histories = [f for f in written if os.path.basename(f) == "history.nc"]
            if not histories:
                problem = "exit 0 without a history.nc"
            for history in histories:
                problem = problem or finite_history(history)
    shutil.rmtree(out, ignore_errors=True)
    last = stderr.strip().splitlines()[-1] if stderr.strip() else ""
    return number, base, kind, problem, f"exit {done.returncode}: {last[:300]}"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("executable")
    parser.add_argument("source_dir")
    parser.add_argument("--cases", type=int, default=300)
    parser.add_argument("--seed", type=int, default=20261216)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--keep", default="", help="write the mutants here and keep them")
    options = parser.parse_args()
    rng = random.Random(options.seed)

    work = options.keep or tempfile.mkdtemp(prefix="blastfdem-fuzz-")
    # The mutants sit beside copies of their bases, so relative paths (EOS sets, the calibration's
    # model and CSVs) resolve as in the tree.
    for folder in ("models", "validation/calibration"):
        shutil.copytree(os.path.join(options.source_dir, folder), os.path.join(work, folder), dirs_exist_ok=True)
    bases = [(p, r, w, "run") for p, r, w in MODEL_BASES] + [(p, r, w, "calibrate") for p, r, w in CALIBRATION_BASES]
    weights = [w for _, _, w, _ in bases]
    cases = []
    for number in range(options.cases):
        path, replacements, _, command = rng.choices(bases, weights)[0]
        with open(os.path.join(options.source_dir, path)) as f:
            text = shorten(f.read(), replacements)
        mutated, kind = mutate(text, rng)
        mutant = os.path.join(work, os.path.dirname(path), f"fuzz-{number:04d}.yaml")
        with open(mutant, "wb") as f:
            f.write(mutated if isinstance(mutated, bytes) else mutated.encode())
        cases.append((number, options.executable, mutant, command, kind, path))

    failures = []
    outcomes = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=options.jobs) as pool:
        for number, base, kind, problem, detail in pool.map(run_case, cases):
            status = detail.split(":")[0]
            outcomes[status] = outcomes.get(status, 0) + 1
            if problem:
                failures.append(f"  fuzz-{number:04d} ({kind} of {base}): {problem}; {detail}")
    print(f"fuzz: {len(cases)} mutants (seed {options.seed}): " +
          ", ".join(f"{count} {status}" for status, count in sorted(outcomes.items())))
    if failures:
        print(f"fuzz: {len(failures)} mutants ended badly (mutants in {work}):")
        print("\n".join(failures))
        return 1
    if not options.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
