#!/usr/bin/python3
"""Writes OUT/index.md for the paper run of tools/run: each figure with its caption and the key
numbers of each scenario (final distance to the Nash equilibrium, time-averaged transit share,
rate updates, validation slope), read from popsim's own output files only.

usage: tools/paper_index.py OUT      (OUT holds fig1/, fig2/, fig3/, fig3_long/ written by `popsim run`)
"""
import csv
import json
import sys
from pathlib import Path

CAPTIONS = {
    "fig1": "Paper Figure 1: RPS (a = 1, b = 2), Smith rho = 1/4, d_ji = |i - j|, fixed lambda = 1.",
    "fig2": "Paper Figure 2: the same game with fixed lambda = 0.5.",
    "fig3": "Paper Figure 3: the same game with lambda tuned by Algorithm 1 (lambda_0 = 1, delta = 0.25).",
    "fig3_long": "Paper Figure 3 continued to t = 10^5 (log time axis): where Algorithm 1 takes the population.",
}


FIGURE_CAPTIONS = {
    "trajectory": "x_i(t), the shares playing each strategy (top), and y_i(t), the shares in transit "
                  "to it (bottom): mean field solid; mean of the ensemble of agents dashed, 5-95% band shaded",
    "simplex": "the path of the in-game state in the simplex: mean field and replicate 0 of the ensemble",
    "lambda": "the revision rate lambda(t) in force (log scale)",
    "validation": "sup over the horizon of ||x_N(t) - x(t)||_2 against N (mean over replicates, 95% "
                  "confidence bars) with an N^(-1/2) reference line",
}


class IndexError_(Exception):
    pass


def read_json(path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise IndexError_(f"{path}: cannot read ({e})")


def time_average(path, column):
    """Trapezoidal time average of one column of a trajectory.csv."""
    try:
        with path.open() as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise IndexError_(f"{path}: cannot read ({e})")
    if len(rows) < 2 or column not in rows[0]:
        raise IndexError_(f"{path}: expected a trajectory with a '{column}' column")
    t = [float(r["t"]) for r in rows]
    v = [float(r[column]) for r in rows]
    area = sum((t[k + 1] - t[k]) * (v[k + 1] + v[k]) / 2 for k in range(len(t) - 1))
    return area / (t[-1] - t[0])


def final_ensemble_means(path):
    """{quantity: mean} at the last time of an ensemble.csv; {} when there is none."""
    if not path.exists():
        return {}
    with path.open() as f:
        rows = list(csv.DictReader(f))
    if not rows or "quantity" not in rows[0]:
        raise IndexError_(f"{path}: expected the header t,quantity,mean,sd,q05,q50,q95")
    last = max(float(r["t"]) for r in rows)
    return {r["quantity"]: float(r["mean"]) for r in rows if float(r["t"]) == last and r["mean"] != ""}


def fmt(v, digits=4):
    return "n/a" if v is None else f"{v:.{digits}g}"


def scenario_section(folder):
    name = folder.name
    lines = [f"## {name}", "", CAPTIONS.get(name, ""), ""]
    mf = read_json(folder / "meanfield" / "summary.json")
    final = mf.get("final", {})
    updates = mf.get("lambda_updates", [])
    lines.append("| quantity | mean field | ensemble mean |")
    lines.append("|---|---|---|")
    ens_final = final_ensemble_means(folder / "ensemble" / "ensemble.csv")
    lines.append(f"| final time | {fmt(final.get('t'))} | |")
    lines.append(f"| final distance to the Nash equilibrium | {fmt(final.get('dist_ne'))} | {fmt(ens_final.get('dist_ne'))} |")
    lines.append(f"| final transit share y | {fmt(final.get('y'))} | {fmt(ens_final.get('y'))} |")
    avg = time_average(folder / "meanfield" / "trajectory.csv", "y")
    lines.append(f"| time-averaged transit share | {fmt(avg)} | |")
    lines.append(f"| rate updates | {len(updates) - 1} | |")
    if len(updates) > 1:
        shown = ", ".join(f"t = {fmt(t)}: {fmt(l)}" for t, l in updates[1:6])
        more = f" (and {len(updates) - 6} more)" if len(updates) > 6 else ""
        lines.append(f"| first updates (t: lambda) | {shown}{more} | |")
        lines.append(f"| final lambda | {fmt(updates[-1][1])} | |")
    val = folder / "validate" / "summary.json"
    if val.exists():
        v = read_json(val)
        ci = v.get("slope_ci") or [None, None]
        verdict = v.get("verdict", "pass" if v.get("pass") else "fail")
        lines.append(f"| validation slope of log sup error vs log N | {fmt(v.get('slope'))}, "
                     f"95% interval [{fmt(ci[0])}, {fmt(ci[1])}] ({verdict}) | |")
    lines.append("")
    for png in sorted((folder / "figures").glob("*.png")):
        lines.append(f"![{name} {png.stem}]({name}/figures/{png.name})")
        lines.append("")
        caption = FIGURE_CAPTIONS.get(png.stem, png.stem.replace("_", " "))
        lines.append(f"*{name}, {png.stem}: {caption}.*")
        lines.append("")
    return lines


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    out = Path(argv[1])
    folders = [out / f for f in ("fig1", "fig2", "fig3", "fig3_long") if (out / f).is_dir()]
    if not folders:
        raise IndexError_(f"{out}: no fig1/, fig2/, fig3/ or fig3_long/ folder (run tools/run first)")
    lines = ["# popsim: the paper's figures", "",
             "Made by `tools/run`. Mean field as lines; ensemble of agents as dashed lines with 5-95% bands.", ""]
    for folder in folders:
        lines += scenario_section(folder)
    tmp = out / "index.md.tmp"
    tmp.write_text("\n".join(lines) + "\n")
    tmp.replace(out / "index.md")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except IndexError_ as e:
        print(f"paper_index.py: error: {e}", file=sys.stderr)
        sys.exit(2)
