"""Run the benchmarks and print tables of ratios to baselines measured in the same run.

Usage: ``python benchmarks/run.py [--quick] [--only modes|transform|dynamics|tracking|echo|cohort|embedded|viewer]``. Results
also go to ``bench-out/results.json`` and ``bench-out/tables.md``. Times are
medians of up to 7 repeats (fewer for baselines slower than 20 s); a baseline
still running after 180 s is stopped and printed as ``>180 s``. Peak memory is
what tracemalloc traces (numpy/scipy allocations) in one extra run.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import platform
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

import bench_cohort
import bench_dynamics
import bench_echo
import bench_embedded
import bench_modes
import bench_tracking
import bench_transform
import bench_viewer
import numpy as np
import scipy
from _harness import format_ratio


def _ms(x):
    if x is None:
        return ">180 s"
    if isinstance(x, str):
        return x
    return f"{1e3 * x:.2f}"


def modes_table(rows):
    lines = [
        "| lowest 50 modes + vectors | ours ms | MiB | eigsh / ours | dense eigh / ours "
        "| LaplacianNd / ours | ours / bare write |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {_ms(r['ours_s'])} | {r['ours_mib']:.1f} "
            f"| {format_ratio(r.get('eigsh_s', 'n/a'), r['ours_s'])} "
            f"| {format_ratio(r.get('dense_s', 'n/a'), r['ours_s'])} "
            f"| {format_ratio(r.get('laplaciannd_s', 'n/a'), r['ours_s'])} "
            f"| {r['ours_s'] / r['bare_write_s']:.2f} |"
        )
    return "\n".join(lines)


def transform_table(rows):
    lines = [
        "| field | forward ms | forward / bare dctn | inverse / bare idctn "
        "| MiB ours / bare | dense 50-mode projection / project(50) "
        "| dense 50-mode synthesis / reconstruct(50) | dense 50-mode projection / forward (all N) |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {_ms(r['forward_s'])} "
            f"| {r['forward_s'] / r['bare_dctn_s']:.2f} "
            f"| {r['inverse_s'] / r['bare_idctn_s']:.2f} "
            f"| {r['forward_mib']:.0f} / {r['bare_mib']:.0f} "
            f"| {r['dense_50_s'] / r['project_50_s']:.1f} "
            f"| {r['dense_synth_50_s'] / r['reconstruct_50_s']:.1f} "
            f"| {r['dense_50_s'] / r['forward_s']:.2f} |"
        )
    return "\n".join(lines)


def dynamics_table(frame_rows, dynmat_rows):
    lines = [
        "| modal dynamics per frame | exact step + reconstruct ms | step alone us "
        "| dense-basis reconstruct / ours | implicit nodal Newmark step / ours |",
        "|---|---:|---:|---:|---:|",
    ]
    for r in frame_rows:
        lines.append(
            f"| {r['case']} | {1e3 * r['ours_s']:.2f} | {1e6 * r['step_s']:.0f} "
            f"| {r['dense_s'] / r['ours_s']:.2f} | {r['nodal_newmark_s'] / r['ours_s']:.1f} |"
        )
    lines += [
        "",
        "| dynamical matrix | bands (all k, 3x3 eigh) ms | MiB | dense eigh (3N) / normal_modes "
        "| dense eigvalsh (3N) / bands | phonopy run_mesh / bands |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for r in dynmat_rows:
        dense = (
            f"{r['dense_eigh_s'] / r['normal_modes_s']:.1f}"
            if "dense_eigh_s" in r
            else "infeasible"
        )
        dense_v = (
            f"{r['dense_eigvalsh_s'] / r['bands_s']:.0f}"
            if "dense_eigvalsh_s" in r
            else "infeasible"
        )
        peer = (
            "not installed"
            if r["phonopy_mesh_s"] is None
            else f"{r['phonopy_mesh_s'] / r['bands_s']:.1f}"
        )
        lines.append(
            f"| {r['case']} | {1e3 * r['bands_s']:.1f} | {r['bands_mib']:.0f} | {dense} "
            f"| {dense_v} | {peer} |"
        )
    return "\n".join(lines)


def variant_table(rows):
    lines = [
        "| phantom variant (defaults otherwise) | worst frame (voxels) | EF % tracked | EF % true |",
        "|---|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['max_distance_voxels']:.3f} | {r['ef_percent']:.1f} "
            f"| {r['true_ef_percent']:.1f} |"
        )
    return "\n".join(lines)


def tracking_tables(timing, accuracy, spec):
    lines = [
        "| tracking, per frame (median of rounds) | edges + distance map ms | fit ms "
        "| total ms (rounds' range) | / default | GN iterations "
        "| mean dist. to truth (voxels) | worst frame | MiB |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in timing:
        lo, hi = r["total_range_s"]
        lines.append(
            f"| {r['case']} | {1e3 * r['forces_s']:.0f} | {1e3 * r['fit_s']:.0f} "
            f"| {1e3 * r['total_s']:.0f} ({1e3 * lo:.0f}-{1e3 * hi:.0f}) "
            f"| {r['ratio_to_default']:.2f} | {r['iterations']:.0f} "
            f"| {r['mean_distance_voxels']:.3f} | {r['max_distance_voxels']:.3f} | {r['peak_mib']:.0f} |"
        )
    lines += [
        "",
        "| phantom | worst frame: mean distance to true endocardium (voxels) | mm "
        "| EF % tracked | EF % true | EDV mL tracked / true | s per frame |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in accuracy:
        lines.append(
            f"| {r['case']} | {r['max_distance_voxels']:.3f} | {r['max_distance_mm']:.2f} "
            f"| {r['ef_percent']:.1f} | {r['true_ef_percent']:.1f} "
            f"| {r['edv_ml']:.1f} / {r['true_edv_ml']:.1f} | {r['seconds_per_frame']:.2f} |"
        )
    lines += [
        "",
        "| modal analysis of the motion | modes for 95 % | modes for 99 % | of |",
        "|---|---:|---:|---:|",
        f"| true material motion of the endocardium | {spec['true_95']} | {spec['true_99']} | {spec['n_modes']} |",
        f"| tracked surface nodes | {spec['tracked_95']} | {spec['tracked_99']} | {spec['n_modes']} |",
    ]
    return "\n".join(lines)


def viewer_table(rows):
    lines = [
        "| superposition per frame (CPU, Python) | reconstruct ms | dense Phi @ q ms "
        "| dense / reconstruct | full inverse transform ms | basis MiB (dense only) |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {1e3 * r['reconstruct_s']:.2f} | {1e3 * r['dense_s']:.2f} "
            f"| {r['dense_s'] / r['reconstruct_s']:.1f} | {1e3 * r['inverse_transform_s']:.2f} "
            f"| {r['basis_mib']:.0f} |"
        )
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes only")
    parser.add_argument(
        "--only",
        choices=[
            "modes",
            "transform",
            "dynamics",
            "tracking",
            "echo",
            "cohort",
            "viewer",
        ],
    )
    args = parser.parse_args()
    out = Path("bench-out")
    out.mkdir(exist_ok=True)
    env = {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "cpus": os.cpu_count(),
        "date": time.strftime("%Y-%m-%d"),
    }
    results = {"env": env}
    tables = []
    if args.only in (None, "transform"):
        results["transform"] = bench_transform.rows(quick=args.quick)
        tables.append(transform_table(results["transform"]))
    if args.only in (None, "dynamics"):
        results["frames"] = bench_dynamics.frame_rows(quick=args.quick)
        results["dynmat"] = bench_dynamics.dynmat_rows(quick=args.quick)
        tables.append(dynamics_table(results["frames"], results["dynmat"]))
    if args.only in (None, "tracking"):
        results["tracking_timing"] = bench_tracking.timing_rows(quick=args.quick)
        accuracy, kept = bench_tracking.accuracy_rows(quick=args.quick)
        results["tracking_accuracy"] = accuracy
        results["tracking_spectrum"] = bench_tracking.spectrum(
            kept, out / "heart_error_vs_modes.png"
        )
        tables.append(
            tracking_tables(
                results["tracking_timing"], accuracy, results["tracking_spectrum"]
            )
        )
        results["tracking_variants"] = bench_tracking.variant_rows(quick=args.quick)
        tables.append(variant_table(results["tracking_variants"]))
        for key, rows, table in (
            (
                "tracking_anatomy",
                bench_tracking.anatomy_rows,
                bench_tracking.anatomy_table,
            ),
            (
                "tracking_unseen",
                bench_tracking.unseen_rows,
                bench_tracking.unseen_table,
            ),
            (
                "tracking_four_terms",
                bench_tracking.four_term_rows,
                functools.partial(bench_tracking.unseen_table, label="all four terms"),
            ),
            ("tracking_thick", bench_tracking.thick_rows, bench_tracking.thick_table),
            (
                "tracking_random",
                bench_tracking.random_rows,
                functools.partial(
                    bench_tracking.unseen_table, label="defaults, drawn at random"
                ),
            ),
            (
                "tracking_random_second",
                bench_tracking.random_rows_second,
                functools.partial(
                    bench_tracking.unseen_table, label="defaults, a second draw"
                ),
            ),
            (
                "tracking_carried_valve",
                bench_tracking.carried_valve_rows,
                functools.partial(
                    bench_tracking.unseen_table, label="a third draw, carried valve"
                ),
            ),
            ("tracking_base", bench_tracking.base_rows, bench_tracking.base_table),
            (
                "tracking_random_all_kinds",
                bench_tracking.random_rows_all_kinds,
                functools.partial(
                    bench_tracking.unseen_table, label="defaults, a draw of all kinds"
                ),
            ),
            (
                "tracking_turned_refit",
                bench_tracking.turned_refit_rows,
                bench_tracking.turned_refit_table,
            ),
            (
                "tracking_seventh_draw",
                bench_tracking.seventh_draw_rows,
                functools.partial(
                    bench_tracking.unseen_table, label="defaults, a seventh draw"
                ),
            ),
            (
                "tracking_slices",
                bench_tracking.slice_rows,
                functools.partial(
                    bench_tracking.unseen_table, label="defaults, slices up to 2x"
                ),
            ),
            (
                "tracking_oblique",
                bench_tracking.oblique_rows,
                functools.partial(
                    bench_tracking.unseen_table, label="defaults, turned grid"
                ),
            ),
            ("tracking_jump", bench_tracking.jump_rows, bench_tracking.jump_table),
            ("tracking_ct", bench_tracking.ct_rows, bench_tracking.ct_table),
            ("tracking_forces", bench_tracking.force_rows, bench_tracking.force_table),
            (
                "tracking_search",
                bench_tracking.search_rows,
                bench_tracking.search_table,
            ),
            ("tracking_twist", bench_tracking.twist_rows, bench_tracking.twist_table),
        ):
            results[key] = rows(quick=args.quick)
            tables.append(table(results[key]))
    if args.only in (None, "echo"):
        results["echo"] = bench_echo.rows(quick=args.quick)
        tables.append(bench_echo.table(results["echo"]))
        results["echo_starts"] = bench_echo.start_rows(quick=args.quick)
        tables.append(bench_echo.start_table(results["echo_starts"]))
        results["echo_both_ways"] = bench_echo.both_ways_rows(quick=args.quick)
        tables.append(bench_echo.both_ways_table(results["echo_both_ways"]))
        results["echo_tracing"] = bench_echo.tracing_offset_rows(quick=args.quick)
        tables.append(bench_echo.tracing_offset_table(results["echo_tracing"]))
        results["echo_apical"] = bench_echo.apical_rows(quick=args.quick)
        tables.append(bench_echo.apical_table(results["echo_apical"]))
        results["echo_phantom"] = bench_echo.phantom_rows(quick=args.quick)
        tables.append(bench_echo.phantom_table(results["echo_phantom"]))
        results["echo_random"] = bench_echo.random_phantom_rows(quick=args.quick)
        tables.append(bench_echo.random_phantom_table(results["echo_random"]))
        results["echo_random_second"] = bench_echo.second_draw_rows(quick=args.quick)
        tables.append(bench_echo.random_phantom_table(results["echo_random_second"]))
        results["echo_variants"] = bench_echo.variant_rows(quick=args.quick)
        tables.append(bench_echo.variant_table(results["echo_variants"]))
        results["echo_noise"] = bench_echo.noise_rows(quick=args.quick)
        tables.append(bench_echo.variant_table(results["echo_noise"]))
        results["echo_pixels"] = bench_echo.pixel_rows(quick=args.quick)
        tables.append(bench_echo.pixel_table(results["echo_pixels"]))
        results["echo_spread"] = bench_echo.spread_rows(quick=args.quick)
        tables.append(bench_echo.spread_table(results["echo_spread"]))
        results["echo_terms"] = bench_echo.term_pull_rows(quick=args.quick)
        tables.append(bench_echo.term_pull_table(results["echo_terms"]))
        results["echo_auto"] = bench_echo.auto_rows(quick=args.quick)
        tables.append(bench_echo.auto_table(results["echo_auto"]))
    if args.only in (None, "cohort"):
        results["cohort_scaling"] = bench_cohort.rows(quick=args.quick)
        tables.append(bench_cohort.table(results["cohort_scaling"]))
        results["cohort_atlas"] = bench_cohort.atlas_rows(quick=args.quick)
        tables.append(bench_cohort.atlas_table(results["cohort_atlas"]))
    if args.only in (None, "embedded"):
        results["embedded"] = bench_embedded.rows(quick=args.quick)
        tables.append(bench_embedded.table(results["embedded"]))
    if args.only in (None, "viewer"):
        results["viewer"] = bench_viewer.rows(quick=args.quick)
        tables.append(viewer_table(results["viewer"]))
    if args.only in (None, "modes"):
        results["modes"] = bench_modes.rows(quick=args.quick)
        tables.append(modes_table(results["modes"]))
        results["mode_search"] = bench_modes.search_rows(quick=args.quick)
        tables.append(bench_modes.search_table(results["mode_search"]))
    text = "\n\n".join(tables)
    print()
    print(
        f"python {env['python']}, numpy {env['numpy']}, scipy {env['scipy']}, {env['cpus']} CPUs"
    )
    print(text)
    (out / "results.json").write_text(json.dumps(results, indent=2) + "\n")
    (out / "tables.md").write_text(text + "\n")


if __name__ == "__main__":
    main()
