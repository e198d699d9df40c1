"""Stroke-based rendering quality against stroke count, beside the gradient-aligned baseline.

    python benchmarks/bench_sbr.py [--counts 50 100 250 500] [--images astronaut face lfw0]
                                   [--out out/bench_sbr]

Targets are grey 128 x 128 faces that ship with scikit-image (no network): the astronaut
portrait (`skimage.data.astronaut`, whole, centre-cropped square), its face (a crop) and
faces of the LFW subset (`skimage.data.lfw_subset`, 25 x 25 px, so bicubically enlarged
and soft). For every count, in the same run:

- bristle: `learn.sbr` fitted freely (continuous greys and widths);
- bristle quantised: the quantisation-aware fit `bristle render` writes (the cell's 5 cup
  greys, 4 brush widths);
- bristle, quantised afterwards: the free fit with `planner.strokes.quantise` as the paper did it
  (k-means widths, greys to the nearest cup);
- baseline: `planner.strokes.synthetic_sets.portrait_rows`, strokes laid along image gradients with the
  picture's grey under them (the examples script's placement), continuous and quantised.

All pictures are `planner.strokes.raster` rasters of the strokes on white at 128 x 128. Writes
bench_sbr.json, bench_sbr.png (PSNR and SSIM curves, mean over images) and
bench_sbr_gallery.png (target | baseline | bristle | bristle quantised at 250 strokes).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch
from skimage import color, data
from skimage.metrics import structural_similarity

from common.atomic import atomic_path, write_text
from cell.cellfile import load_cell
from learn.sbr import SBRConfig, fit_strokes, psnr, radius_levels
from learn.sbr_image import prepare_target
from learn.torch_raster import pixels_to_strokes
from planner.strokes.quantise import quantise
from planner.strokes.raster import rasterize
from planner.strokes.readers.paper import rows_to_strokes
from planner.strokes.synthetic_sets import portrait_rows

SIZE = 128
CANVAS = (0.25, 0.25)  # m, square like the default cell's canvas
METHODS = ("bristle", "bristle quantised", "bristle quantised afterwards", "baseline",
           "baseline quantised")


def targets(names: list[str]) -> dict[str, np.ndarray]:
    astronaut = color.rgb2gray(data.astronaut())
    faces = data.lfw_subset()[:100]  # the first 100 images of the subset are faces
    out = {}
    for name in names:
        if name == "astronaut":
            img = astronaut
        elif name == "face":
            img = astronaut[20:260, 130:370]
        elif name.startswith("lfw") and name[3:].isdigit():
            img = faces[int(name[3:])]
        else:
            raise SystemExit(f"unknown image {name!r}: astronaut, face or lfwN (N < 100)")
        out[name] = prepare_target(np.clip(img, 0, 1), CANVAS, SIZE)
    return out


def scores(strokes, target) -> tuple[float, float, np.ndarray]:
    image = rasterize(strokes, CANVAS, shape=target.shape)
    return psnr(image, target), float(structural_similarity(image, target.astype(float),
                                                            data_range=1.0)), image


def run_one(target: np.ndarray, n: int, cups: np.ndarray, seed: int) -> dict:
    config = SBRConfig()
    out, pictures = {}, {}
    free = fit_strokes(target, n, config, seed=seed, progress=False)
    fitted = pixels_to_strokes(free.ctrl, free.radii, free.greys, CANVAS, target.shape)
    levels = radius_levels(n, target.shape, config)
    aware = fit_strokes(target, n, config, seed=seed, progress=False, grey_levels=cups,
                        radius_levels=levels)
    aware_strokes, _ = quantise(pixels_to_strokes(aware.ctrl, aware.radii, aware.greys, CANVAS,
                                                  target.shape), CANVAS, cups,
                                width_levels=2 * levels * CANVAS[0] / target.shape[1],
                                grey_mapping="stroke")
    base = rows_to_strokes(portrait_rows(n, seed, image=target), CANVAS)
    sets = {"bristle": fitted, "bristle quantised": aware_strokes,
            "bristle quantised afterwards": quantise(fitted, CANVAS, cups)[0],
            "baseline": base, "baseline quantised": quantise(base, CANVAS, cups)[0]}
    for name, strokes in sets.items():
        p, s, pictures[name] = scores(strokes, target)
        out[name] = {"psnr": round(p, 3), "ssim": round(s, 4)}
    out["seconds"] = {"bristle": round(free.seconds, 2),
                      "bristle quantised": round(aware.seconds, 2)}
    return out, pictures


def plot(results: dict, counts: list[int], gallery: dict, path: Path, gallery_path: Path):
    from common.plotting import pyplot

    plt = pyplot()

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, metric in zip(axes, ("psnr", "ssim")):
        for method, style in zip(METHODS, ("o-", "s-", "s:", "^--", "v:")):
            mean = [np.mean([r[str(n)][method][metric] for r in results.values()])
                    for n in counts]
            ax.plot(counts, mean, style, label=method)
        ax.set_xscale("log")
        ax.minorticks_off()
        ax.set_xticks(counts, [str(n) for n in counts])
        ax.set_xlabel("strokes")
        ax.set_ylabel("PSNR (dB)" if metric == "psnr" else "SSIM")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"grey {SIZE} x {SIZE} faces ({', '.join(results)}), mean over images")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)
    names = list(gallery)
    cols = ["target", "baseline", "bristle", "bristle quantised"]
    fig, axes = plt.subplots(len(names), len(cols), figsize=(2.4 * len(cols), 2.5 * len(names)),
                             squeeze=False)
    for i, name in enumerate(names):
        for j, col in enumerate(cols):
            axes[i, j].imshow(gallery[name][col], cmap="gray", vmin=0, vmax=1)
            axes[i, j].set_xticks([])
            axes[i, j].set_yticks([])
            if i == 0:
                axes[i, j].set_title(col, fontsize=9)
    fig.tight_layout()
    with atomic_path(gallery_path) as tmp:
        fig.savefig(tmp, dpi=100)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--counts", type=int, nargs="+", default=[50, 100, 250, 500])
    parser.add_argument("--images", nargs="+", default=["astronaut", "face", "lfw0"])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("out/bench_sbr"))
    args = parser.parse_args(argv)
    cups = load_cell(None).greys
    start = time.perf_counter()
    results, gallery = {}, {}
    for name, target in targets(args.images).items():
        results[name] = {}
        for n in args.counts:
            res, pictures = run_one(target, n, cups, args.seed)
            results[name][str(n)] = res
            if n == 250 or (250 not in args.counts and n == max(args.counts)):
                gallery[name] = {"target": target, **pictures}
            row = "  ".join(f"{m} {res[m]['psnr']:6.2f} dB / {res[m]['ssim']:.3f}"
                            for m in METHODS)
            secs = res["seconds"]
            print(f"{name:9s} {n:4d} strokes: {row}  [fits {secs['bristle']:.0f} s, "
                  f"{secs['bristle quantised']:.0f} s]", flush=True)
    summary = {}
    for n in args.counts:
        mean = {m: float(np.mean([results[i][str(n)][m]["psnr"] for i in results]))
                for m in METHODS}
        summary[str(n)] = {
            "psnr_mean": {m: round(v, 3) for m, v in mean.items()},
            "bristle_minus_baseline_db": round(mean["bristle"] - mean["baseline"], 3),
            "quantised_minus_baseline_quantised_db":
                round(mean["bristle quantised"] - mean["baseline quantised"], 3),
            "quantisation_loss_db": {
                "aware": round(mean["bristle"] - mean["bristle quantised"], 3),
                "afterwards": round(mean["bristle"] - mean["bristle quantised afterwards"], 3)},
            "seconds_mean": {k: round(float(np.mean([results[i][str(n)]["seconds"][k]
                                                     for i in results])), 2)
                             for k in ("bristle", "bristle quantised")}}
    print("\nmean over images (PSNR dB):")
    for n, s in summary.items():
        print(f"  {n:>4s} strokes: bristle {s['psnr_mean']['bristle']:.2f} vs baseline "
              f"{s['psnr_mean']['baseline']:.2f} (+{s['bristle_minus_baseline_db']:.2f} dB); "
              f"quantised {s['psnr_mean']['bristle quantised']:.2f} vs baseline quantised "
              f"{s['psnr_mean']['baseline quantised']:.2f}; quantisation loss "
              f"{s['quantisation_loss_db']['aware']:.2f} dB aware, "
              f"{s['quantisation_loss_db']['afterwards']:.2f} dB afterwards; fit "
              f"{s['seconds_mean']['bristle']:.1f} s / "
              f"{s['seconds_mean']['bristle quantised']:.1f} s")
    doc = {"size": SIZE, "canvas_m": CANVAS, "cup_greys": cups.tolist(), "widths": 4,
           "seed": args.seed, "torch_threads_while_fitting": SBRConfig().threads,
           "device": "cpu", "results": results, "summary": summary,
           "total_seconds": round(time.perf_counter() - start, 1)}
    args.out.mkdir(parents=True, exist_ok=True)
    write_text(args.out / "bench_sbr.json", json.dumps(doc, indent=1) + "\n")
    plot(results, args.counts, gallery, args.out / "bench_sbr.png",
         args.out / "bench_sbr_gallery.png")
    print(f"wrote {args.out / 'bench_sbr.json'}, bench_sbr.png, bench_sbr_gallery.png "
          f"({doc['total_seconds']:.0f} s)")
    return 0


if __name__ == "__main__":
    torch.manual_seed(0)
    raise SystemExit(main())
