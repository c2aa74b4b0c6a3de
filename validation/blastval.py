"""Shared helpers of the validation scripts: reading histories, checking values against
references with a stated tolerance, drawing figures, writing a case's report fragment.

Each case script is called by `blastfdem validate` as
    /usr/bin/python3 SCRIPT CASE_DIR OUT_DIR BLASTFDEM
with the model runs of its case.yaml already in OUT_DIR/runs/<name>/history.nc. It writes
OUT_DIR/report.md and its figures, and exits 0 when every check passed, 1 otherwise.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import netCDF4  # noqa: E402


class History:
    """One run's history.nc: series by variable and label."""

    def __init__(self, path):
        self.path = path
        self.data = netCDF4.Dataset(path)
        self.time = self.data["time"][:].filled()

    def labels(self, dimension):
        var = self.data[dimension + "_name"]
        return ["".join(c.decode() for c in row.compressed()) for row in var[:]]

    def series(self, name, entry=None):
        var = self.data[name]
        values = var[:].filled()
        if entry is None:
            return values
        dimension = var.dimensions[1]
        index = entry if isinstance(entry, int) else self.labels(dimension).index(entry)
        return values[:, index]

    def units(self, name):
        return self.data[name].units


class Case:
    def __init__(self, title):
        self.case_dir = os.path.abspath(sys.argv[1])
        self.out_dir = os.path.abspath(sys.argv[2])
        self.blastfdem = sys.argv[3] if len(sys.argv) > 3 else "blastfdem"
        self.name = os.path.basename(self.case_dir)
        self.title = title
        self.rows = []
        self.sections = []
        self.failures = 0
        os.makedirs(self.out_dir, exist_ok=True)

    def history(self, run):
        return History(os.path.join(self.out_dir, "runs", run, "history.nc"))

    def check(self, quantity, value, reference, tolerance, unit="", relative=True, why=""):
        """Records value vs reference; passes when |value - reference| <= tolerance
        (relative to |reference| when relative)."""
        difference = value - reference
        measure = abs(difference) / abs(reference) if relative and reference != 0 else abs(difference)
        passed = math.isfinite(value) and measure <= tolerance
        self.failures += 0 if passed else 1
        tol_text = f"{tolerance:.1e} rel" if relative else f"{tolerance:.3g} {unit}"
        self.rows.append((quantity, f"{value:.6g} {unit}", f"{reference:.6g} {unit}",
                          f"{measure:.2e}" + (" rel" if relative else f" {unit}"), tol_text,
                          "pass" if passed else "**FAIL**", why))
        return passed

    def open_criterion(self, quantity, value, target, why=""):
        """Records a criterion the project has not met yet (an open issue's), measured and shown
        as not met without failing the case: |value| <= target."""
        met = math.isfinite(value) and abs(value) <= target
        self.rows.append((quantity, f"{value:.6g}", "", "", f"{target:.3g}",
                          "met" if met else "**NOT MET (open)**", why))
        return met

    def check_true(self, quantity, condition, detail, why=""):
        self.failures += 0 if condition else 1
        self.rows.append((quantity, detail, "", "", "", "pass" if condition else "**FAIL**", why))

    def text(self, markdown):
        self.sections.append(markdown)

    def figure(self, fig, filename, caption):
        path = os.path.join(self.out_dir, filename)
        fig.tight_layout()
        fig.savefig(path + ".tmp.png", dpi=110)
        os.replace(path + ".tmp.png", path)
        plt.close(fig)
        self.sections.append(f"![{caption}]({self.name}/{filename})\n\n*{caption}*\n")

    def finish(self):
        lines = [f"## {self.name}: {self.title}\n"]
        lines.append("| quantity | value | reference | difference | tolerance | result | why this tolerance |")
        lines.append("|---|---|---|---|---|---|---|")
        for row in self.rows:
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")
        lines.extend(self.sections)
        with open(os.path.join(self.out_dir, "report.md.tmp"), "w") as out:
            out.write("\n".join(lines) + "\n")
        os.replace(os.path.join(self.out_dir, "report.md.tmp"), os.path.join(self.out_dir, "report.md"))
        sys.exit(0 if self.failures == 0 else 1)


def time_plot(title, ylabel, curves, xscale=1e3, xlabel="time (ms)"):
    """curves: list of (label, t, y, style)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for label, t, y, style in curves:
        ax.plot(t * xscale, y, style, label=label)
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def read_vtu(path):
    """Arrays of a VTK XML UnstructuredGrid written by blastfdem (raw appended data): a dict of
    numpy arrays by DataArray name, shaped (n, components)."""
    import re

    import numpy as np

    with open(path, "rb") as f:
        content = f.read()
    marker = content.index(b'<AppendedData encoding="raw">')
    start = content.index(b"_", marker) + 1
    xml = content[:marker].decode()
    types = {"Float64": np.float64, "Int64": np.int64, "Int32": np.int32, "UInt8": np.uint8}
    arrays = {}
    for match in re.finditer(r'<DataArray type="(\w+)" Name="(\w+)" NumberOfComponents="(\d+)" '
                             r'format="appended" offset="(\d+)"', xml):
        kind, name, components, offset = match.group(1), match.group(2), int(match.group(3)), int(match.group(4))
        position = start + offset
        size = int(np.frombuffer(content[position:position + 8], dtype=np.uint64)[0])
        values = np.frombuffer(content[position + 8:position + 8 + size], dtype=types[kind])
        arrays[name] = values.reshape(-1, components) if components > 1 else values
    return arrays


def snapshots(run_dir):
    """(time, solid vtu path, cracks vtu path) of a run's mesh.pvd, in time order."""
    import re

    with open(os.path.join(run_dir, "mesh.pvd")) as f:
        text = f.read()
    entries = re.findall(r'<DataSet timestep="([^"]+)" part="(\d)" file="([^"]+)"/>', text)
    solids = {float(t): os.path.join(run_dir, p) for t, part, p in entries if part == "0"}
    cracks = {float(t): os.path.join(run_dir, p) for t, part, p in entries if part == "1"}
    return [(t, solids[t], cracks.get(t)) for t in sorted(solids)]
