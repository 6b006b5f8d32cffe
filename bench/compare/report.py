#!/usr/bin/env python3
"""Reads the `RESULT key=value ...` lines of one bench/compare run and prints the table of
times, accuracies and ratios (README.md explains every row).

  report.py RESULTS_FILE [--markdown]
"""

import math
import sys

# Matched accuracy for the rocking ride: the residual semi-amplitude within this many
# degrees of the SciPy DOP853 rtol 1e-13 / atol 1e-15 reference, on both rides.
MATCH_DEG = 1e-6

TARGET_RIDE, TARGET_SWEEP, TARGET_STEPPING = 300, 500, 10_000


def parse(path):
    rows = []
    with open(path) as f:
        for line in f:
            if not line.startswith("RESULT "):
                continue
            row = {}
            for item in line.split()[1:]:
                k, _, v = item.partition("=")
                try:
                    row[k] = float(v)
                except ValueError:
                    row[k] = v
            rows.append(row)
    return rows


def pick(rows, **kw):
    return [r for r in rows if all(r.get(k) == v for k, v in kw.items())]


def fmt_time(s):
    if not isinstance(s, float) or math.isnan(s):
        return "–"
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if s >= scale:
            return f"{s / scale:.3g} {unit}"
    return f"{s:.3g} s"


def main():
    rows = parse(sys.argv[1])
    md = "--markdown" in sys.argv
    out = []

    def table(header, body):
        if md:
            if out and out[-1]:
                out.append("")  # a Markdown table must not continue a paragraph
            out.append("| " + " | ".join(header) + " |")
            out.append("|" + "---|" * len(header))
            out.extend("| " + " | ".join(str(c) for c in r) + " |" for r in body)
        else:
            widths = [max(len(str(c)) for c in col) for col in zip(header, *body)]
            line = lambda r: "  ".join(str(c).ljust(w) for c, w in zip(r, widths))
            out.append(line(header))
            out.append("  ".join("-" * w for w in widths))
            out.extend(line(r) for r in body)
        out.append("")

    summary = []

    # --- one rocking ride -------------------------------------------------------------
    refs = {r["shaper"]: r["residual_rad"] for r in pick(rows, kind="ride", side="scipy-reference")}
    rust_configs = {}
    for r in pick(rows, kind="ride", side="rust"):
        rust_configs.setdefault(r["rtol"], {})[r["shaper"]] = r
    # The scenario's own tolerance (marked default=True; older runs had only that one).
    rust = next((by for by in rust_configs.values()
                 if by["none"].get("default", "true") in ("true", True)), None)
    if refs and rust:
        out.append("One rocking ride (default scenario, Table 7, 3 m ending at the clamp), "
                   "CPU time per ride on one core, best of N")
        body = []
        configs = {}
        for r in pick(rows, kind="ride", side="scipy"):
            configs.setdefault((r["method"], r["rtol"]), {})[r["shaper"]] = r
        err = lambda r: abs(math.degrees(r["residual_rad"] - refs[r["shaper"]]))
        for shaper in ("none", "zv"):
            ru = rust[shaper]
            for rtol, by in rust_configs.items():
                r = by[shaper]
                note = " (default)" if by is rust else ""
                body.append([shaper, f"rust {r.get('method', '?')} {rtol:g}{note}", fmt_time(r["cpu_s"]),
                             fmt_time(r["time_s"]), f"{math.degrees(r['residual_rad']):.10f}",
                             f"{err(r):.1e}", f"{r['rhs_evaluations']:.0f}",
                             f"{r['cpu_s'] / ru['cpu_s']:.2f}×"])
            for (method, rtol), by in configs.items():
                r = by[shaper]
                body.append([shaper, f"scipy {method} {rtol:g}", fmt_time(r["cpu_s"]),
                             fmt_time(r["time_s"]), f"{math.degrees(r['residual_rad']):.10f}",
                             f"{err(r):.1e}", f"{r['rhs_evaluations']:.0f}",
                             f"{r['cpu_s'] / ru['cpu_s']:.0f}×"])
        table(["shaper", "side, method, rtol=atol", "cpu/ride", "wall/ride", "residual (deg)",
               "abs. error vs ref (deg)", "RHS evals", "cpu vs rust default"], body)
        both = lambda by: sum(by[s]["cpu_s"] for s in ("none", "zv"))
        ok = lambda by: all(err(by[s]) <= MATCH_DEG for s in ("none", "zv"))
        rust_ok = ok(rust)
        matched = [(both(by), m, t) for (m, t), by in configs.items() if ok(by)]
        rust_cpu = both(rust)
        if matched:
            cpu, method, rtol = min(matched)
            ratio = cpu / rust_cpu
            summary.append(["per ride, 1 core (mean of unshaped + ZV): rust default vs fastest "
                            f"SciPy within {MATCH_DEG:g}° (rust within: {rust_ok})",
                            f"scipy {method} {rtol:g}", fmt_time(cpu / 2), fmt_time(rust_cpu / 2),
                            f"{ratio:.0f}×", f"≥ {TARGET_RIDE}×",
                            "met" if ratio >= TARGET_RIDE else "NOT met"])
            rust_matched = [(both(by), t) for t, by in rust_configs.items() if ok(by)]
            if len(rust_configs) > 1 and rust_matched:
                rcpu, rtol_r = min(rust_matched)
                summary.append([f"per ride, 1 core: each side's fastest setting within "
                                f"{MATCH_DEG:g}° (rust {rust['none'].get('method', '?')} {rtol_r:g})",
                                f"scipy {method} {rtol:g}", fmt_time(cpu / 2),
                                fmt_time(rcpu / 2), f"{cpu / rcpu:.0f}×", f"≥ {TARGET_RIDE}×",
                                "met" if cpu / rcpu >= TARGET_RIDE else "NOT met"])
        same = configs.get(("RK45", rust["none"]["rtol"]))
        if same:
            cpu = both(same)
            summary.append(["per ride, 1 core: SciPy's default method (RK45) at our default "
                            "tolerance vs our default",
                            f"scipy RK45 {rust['none']['rtol']:g}", fmt_time(cpu / 2),
                            fmt_time(rust_cpu / 2), f"{cpu / rust_cpu:.0f}×", "(info)", ""])

    # --- the Fig. 65 sweep ------------------------------------------------------------
    rs = {int(r["threads"]): r for r in pick(rows, kind="sweep", side="rust")}
    ss = {int(r["processes"]): r for r in pick(rows, kind="sweep", side="scipy")}
    if rs or ss:
        out.append("Fig. 65 residual sweep: 151 distances × 31 speeds, unshaped + ZV = 9 362 "
                   "rides (SciPy on a stated subset, extrapolated by point count), wall time")
        body = []
        for t, r in sorted(rs.items()):
            body.append([f"rust, {t} thread(s)", f"{r['points']:.0f}", f"{r['rides']:.0f}",
                         fmt_time(r["time_s"]), fmt_time(r["cpu_s"]), fmt_time(r["time_s"]),
                         "–"])
        for p, r in sorted(ss.items()):
            body.append([f"scipy {r['method']} {r['rtol']:g}, {p} process(es)",
                         f"{r['points']:.0f}", f"{r['rides']:.0f}", fmt_time(r["time_s"]),
                         fmt_time(r["cpu_s"]), fmt_time(r["extrapolated_full_s"]),
                         f"{r['max_abs_diff_vs_rust_deg']:.1e}"])
        table(["side", "points run", "rides run", "wall", "cpu", "wall, full 9 362 rides",
               "max abs. diff vs rust (deg)"], body)
        for p, r in sorted(ss.items()):
            if "max_abs_err_scipy_deg" in r:
                out.append(f"Accuracy on the {r['points']:.0f}-point subset against "
                           f"{r['reference'].replace(':', ' rtol ', 1).replace(':', ' atol ')}: "
                           f"max abs. error: scipy {r['max_abs_err_scipy_deg']:.1e}°, "
                           f"rust {r['max_abs_err_rust_deg']:.1e}°")
                out.append("")
        if 1 in rs and 2 in rs:
            summary.append(["sweep parallel speed-up, rust 2 threads vs 1", "", "", "",
                            f"{rs[1]['time_s'] / rs[2]['time_s']:.2f}×", "≥ 1.8×",
                            "met" if rs[1]["time_s"] / rs[2]["time_s"] >= 1.8 else "NOT met"])
        if 1 in rs and 1 in ss:
            r = ss[1]
            cpu_full = r["cpu_s"] * r["full_points"] / r["points"]
            summary.append(["sweep, total CPU time (load-independent): rust vs scipy 1 process",
                            f"scipy {r['method']} {r['rtol']:g}", fmt_time(cpu_full),
                            fmt_time(rs[1]["cpu_s"]), f"{cpu_full / rs[1]['cpu_s']:.0f}×",
                            "(info)", ""])
        if 2 in rs:
            for p, r in sorted(ss.items()):
                ratio = r["extrapolated_full_s"] / rs[2]["time_s"]
                summary.append([f"sweep, rust on 2 threads vs scipy on {p} process(es)",
                                f"scipy {r['method']} {r['rtol']:g}",
                                fmt_time(r["extrapolated_full_s"]), fmt_time(rs[2]["time_s"]),
                                f"{ratio:.0f}×", f"≥ {TARGET_SWEEP}×",
                                "met" if ratio >= TARGET_SWEEP else "NOT met"])

    # --- ch. II stepping --------------------------------------------------------------
    ro = pick(rows, kind="stepping", side="rust")
    oc = pick(rows, kind="stepping", side="octave")
    if ro:
        out.append("Ch. II stepping algorithm (Fig. 24): Table 1 conductor, 90 kg at 0.38 m/s, "
                   "3.5 m in 3 500 bodies of 1 mm, stopping 1 cm before the clamp; CPU time")
        r = ro[0]
        body = [["rust (exact propagation per body)", fmt_time(r["cpu_s"]),
                 fmt_time(r["time_s"]), f"{r['final_deflection_m']:.10e}",
                 f"{r['residual_m']:.6e}", "–"]]
        for o in oc:
            rel = abs(o["final_deflection_m"] - r["final_deflection_m"]) / abs(
                r["final_deflection_m"])
            body.append([f"octave ode45 per body, RelTol {o['reltol']:g} AbsTol {o['abstol']:g}",
                         fmt_time(o["cpu_s"]), fmt_time(o["time_s"]),
                         f"{o['final_deflection_m']:.10e}", f"{o['residual_m']:.6e}",
                         f"{rel:.1e}"])
        table(["side", "cpu/ride", "wall/ride", "final deflection (m)", "residual (m)",
               "rel. diff of deflection vs rust"], body)
        for o in oc:
            ratio = o["cpu_s"] / r["cpu_s"]
            summary.append([f"stepping vs octave ode45 (RelTol {o['reltol']:g})", "",
                            fmt_time(o["cpu_s"]), fmt_time(r["cpu_s"]), f"{ratio:.0f}×",
                            f"≥ {TARGET_STEPPING}×",
                            "met" if ratio >= TARGET_STEPPING else "NOT met"])

    if summary:
        out.append("Summary")
        table(["comparison", "other side", "other", "rust", "ratio", "target", ""], summary)
    print("\n".join(out))


if __name__ == "__main__":
    main()
