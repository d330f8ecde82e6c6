#!/usr/bin/python3
"""Plots for Nusselt's report and `nusselt plot-map`, drawn with matplotlib.

The C++ side (src/report) computes every number and writes it as JSON / .npy; this script
only draws. It is embedded in the nusselt binary and run as `/usr/bin/python3 - CMD ...`,
and can be run by hand on the data files a report leaves in its data/ folder:

  /usr/bin/python3 tools/nusselt_plots.py map        report/data/map_ellipse.json out.svg
  /usr/bin/python3 tools/nusselt_plots.py convergence report/data/convergence.json report/
  /usr/bin/python3 tools/nusselt_plots.py errormaps  report/data/errormaps.json report/
  /usr/bin/python3 tools/nusselt_plots.py variance   report/data/cone_variance.json out.png
  /usr/bin/python3 tools/nusselt_plots.py batch      report/data/plot_jobs.json  (in report/)

Exit status: 0 ok, 2 bad arguments or input, 3 matplotlib / numpy missing.
"""
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
    import numpy as np
except ImportError as exc:  # pragma: no cover - depends on the machine
    sys.stderr.write(
        "nusselt_plots: error: %s (%s): install Debian's python3-matplotlib and "
        "python3-numpy\n" % (exc, sys.executable))
    sys.exit(3)

# Deterministic SVG output (no random ids, no date).
matplotlib.rcParams["svg.hashsalt"] = "nusselt"
matplotlib.rcParams["font.size"] = 9
SAVE_META = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}


def fail(msg):
    sys.stderr.write("nusselt_plots: error: %s\n" % msg)
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as exc:
        fail("cannot read %s: %s" % (path, exc))


def save(fig, path, dpi=110):
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in ("png", "svg", "pdf"):
        fail("output %s: use .png, .svg or .pdf" % path)
    fig.savefig(path, dpi=dpi, bbox_inches="tight", metadata=SAVE_META.get(ext))
    plt.close(fig)


# ---------------------------------------------------------------------------------------
# map figures


def stratum_colour(i, j, n):
    """A 2-D colour code: red grows with s, blue with t, a checkerboard in green."""
    return ((i + 0.5) / n * 0.85 + 0.1, 0.3 + 0.35 * ((i + j) % 2), (j + 0.5) / n * 0.85 + 0.1)


def draw_region(ax, data, outline=True):
    e = data["ellipse"]
    th = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(th), np.sin(th), color="0.6", lw=0.8, ls="--", zorder=1,
            label="horizon (unit circle)")
    ax.plot(e["xe"] + e["ax"] * np.cos(th), e["ay"] * np.sin(th), color="0.6", lw=0.8, ls=":",
            zorder=1, label="projected cap ellipse")
    if outline:
        o = np.asarray(data["outline"])
        ax.plot(o[:, 0], o[:, 1], color="k", lw=1.6, zorder=5, label="visible region")


def frame_region(ax, data):
    o = np.asarray(data["outline"])
    lo, hi = o.min(axis=0), o.max(axis=0)
    c, half = (lo + hi) / 2, max(hi - lo) / 2 * 1.12 + 1e-12
    ax.set_xlim(c[0] - half, c[0] + half)
    ax.set_ylim(c[1] - half, c[1] + half)
    ax.set_aspect("equal")
    ax.set_xlabel("x (towards the light)")
    ax.set_ylabel("y")


def cmd_map(args):
    if len(args) != 2:
        fail("usage: map DATA.json OUT.png|svg")
    data = load(args[0])
    n = int(data["grid"])
    maps = data["maps"]
    fig, axes = plt.subplots(len(maps), 3, figsize=(11.5, 3.9 * len(maps)), squeeze=False)
    dom = np.asarray(data["domain_points"])
    for row, m in enumerate(maps):
        a0, a1, a2 = axes[row]
        # The unit square: strata and their jittered points.
        polys, cols = [], []
        for k in range(n * n):
            i, j = k % n, k // n
            polys.append([(i / n, j / n), ((i + 1) / n, j / n), ((i + 1) / n, (j + 1) / n),
                          (i / n, (j + 1) / n)])
            cols.append(stratum_colour(i, j, n))
        a0.add_collection(PolyCollection(polys, facecolors=cols, edgecolors="w", linewidths=0.3))
        a0.scatter(dom[:, 0], dom[:, 1], s=3, c="k", zorder=3)
        a0.set_xlim(0, 1)
        a0.set_ylim(0, 1)
        a0.set_aspect("equal")
        a0.set_xlabel("s")
        a0.set_ylabel("t")
        a0.set_title("%dx%d jittered strata of [0,1]$^2$" % (n, n))
        # Iso-curves over the outline.
        draw_region(a1, data)
        for c in m["iso_s"]:
            p = np.asarray(c["points"])
            a1.plot(p[:, 0], p[:, 1], color="tab:blue", lw=0.8, zorder=3)
        for c in m["iso_t"]:
            p = np.asarray(c["points"])
            a1.plot(p[:, 0], p[:, 1], color="tab:orange", lw=0.8, zorder=3)
        a1.plot([], [], color="tab:blue", lw=0.8, label="iso-s")
        a1.plot([], [], color="tab:orange", lw=0.8, label="iso-t")
        frame_region(a1, data)
        if row == len(maps) - 1:
            handles, labels = a1.get_legend_handles_labels()
            fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=8, frameon=False,
                       bbox_to_anchor=(0.5, -0.01))
        a1.set_title("%s map: iso-s / iso-t curves" % m["name"])
        # Warped strata.
        draw_region(a2, data, outline=True)
        cells = [np.asarray(c["polygon"]) for c in m["cells"]]
        cols = [stratum_colour(c["i"], c["j"], n) for c in m["cells"]]
        a2.add_collection(PolyCollection(cells, facecolors=cols, edgecolors=(1, 1, 1, 0.45), linewidths=0.15,
                                         zorder=2))
        p = np.asarray(m["points"])
        a2.scatter(p[:, 0], p[:, 1], s=1.5, c="k", zorder=4)
        frame_region(a2, data)
        a2.set_title("%s map: warped strata (one sample each)" % m["name"])
    title = data.get("title") or ""
    sub = "alpha = %.4g, beta = %.4g rad: %s, projected solid angle F = %.5g" % (
        data["alpha"], data["beta"], data["configuration"].replace("_", "+"),
        data["projected_solid_angle"])
    fig.suptitle((title + "\n" if title else "") + sub, fontsize=10)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    save(fig, args[1])


# ---------------------------------------------------------------------------------------
# convergence plots


def cmd_convergence(args):
    """DATA.json: {"plots": [{"file", "title", "x": "spp"|"seconds", "series": [{"label",
    "x": [...], "y": [...], "rate": r or null, "style": {...}}]}]}; writes every file into
    OUTDIR."""
    if len(args) != 2:
        fail("usage: convergence DATA.json OUTDIR")
    data, outdir = load(args[0]), args[1]
    for plot in data["plots"]:
        fig, ax = plt.subplots(figsize=(6.4, 4.6))
        for s in plot["series"]:
            x, y = np.asarray(s["x"], float), np.asarray(s["y"], float)
            ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
            if not ok.any():
                continue
            label = s["label"]
            if s.get("rate") is not None:
                label += "  (slope %.2f)" % s["rate"]
            st = s.get("style", {})
            ax.loglog(x[ok], y[ok], marker=st.get("marker", "o"), ls=st.get("ls", "-"),
                      color=st.get("color"), lw=1.2, ms=4, label=label)
            if s.get("fit") is not None and ok.sum() >= 2:
                c, r = s["fit"]["log10_c"], s["fit"]["rate"]
                xs = np.array([x[ok].min(), x[ok].max()])
                ax.loglog(xs, 10 ** c * xs ** r, color=st.get("color"), lw=0.6, ls=":")
        for g in plot.get("guides", []):
            xs = np.asarray(g["x"], float)
            ax.loglog(xs, np.asarray(g["y"], float), color="0.5", lw=0.8, ls="--")
            ax.annotate(g["label"], (xs[-1], g["y"][-1]), fontsize=7, color="0.4",
                        xytext=(2, 0), textcoords="offset points")
        ax.set_xlabel(plot.get("xlabel", plot["x"]))
        ax.set_ylabel(plot.get("ylabel", "MSE"))
        ax.set_title(plot["title"], fontsize=9)
        ax.grid(True, which="both", alpha=0.25)
        ax.legend(fontsize=6.5, ncol=1, loc="best", framealpha=0.85)
        fig.tight_layout()
        save(fig, os.path.join(outdir, plot["file"]))


# ---------------------------------------------------------------------------------------
# error maps


def read_npy(path):
    try:
        return np.load(path)
    except (OSError, ValueError) as exc:
        fail("cannot read %s: %s" % (path, exc))


def cmd_errormaps(args):
    """DATA.json: {"vmin", "vmax" (log10 range), "colormap", "legend": {"file", "label"},
    "maps": [{"npy", "png", "crops": [{"x", "y", "w", "h", "png"}]}]}, paths relative to
    BASEDIR. Relative squared error is drawn on a log10 scale."""
    if len(args) != 2:
        fail("usage: errormaps DATA.json BASEDIR")
    data, base = load(args[0]), args[1]
    vmin, vmax = float(data["vmin"]), float(data["vmax"])
    cmap = plt.get_cmap(data.get("colormap", "inferno"))
    norm = matplotlib.colors.Normalize(vmin=vmin, vmax=vmax)
    tiny = 10.0 ** (vmin - 3)
    for m in data["maps"]:
        e = read_npy(os.path.join(base, m["npy"]))
        rgb = cmap(norm(np.log10(np.maximum(e, tiny))))[..., :3]
        plt.imsave(os.path.join(base, m["png"]), rgb, metadata=SAVE_META["png"])
        for c in m.get("crops", []):
            x, y, w, h = int(c["x"]), int(c["y"]), int(c["w"]), int(c["h"])
            plt.imsave(os.path.join(base, c["png"]), rgb[y:y + h, x:x + w],
                       metadata=SAVE_META["png"])
    leg = data["legend"]
    fig, ax = plt.subplots(figsize=(5.2, 0.75))
    cb = matplotlib.colorbar.ColorbarBase(ax, cmap=cmap, norm=norm, orientation="horizontal")
    ticks = np.arange(np.ceil(vmin), np.floor(vmax) + 1)
    cb.set_ticks(ticks)
    cb.set_ticklabels(["$10^{%d}$" % t for t in ticks])
    cb.set_label(leg.get("label", "relative squared error"), fontsize=8)
    fig.tight_layout()
    save(fig, os.path.join(base, leg["file"]), dpi=120)


# ---------------------------------------------------------------------------------------
# where the method pays: the cone's relative variance over (alpha, beta) and set-ups


def mass_levels(f, masses=(0.9, 0.5)):
    """Fraction levels whose upper sets hold the given shares of the set-ups."""
    v = np.sort(np.asarray(f, float).ravel())[::-1]
    c = np.cumsum(v)
    levels = []
    for m in masses:
        k = min(int(np.searchsorted(c, m * c[-1])), len(v) - 1)
        levels.append(v[k])
    return sorted(set(x for x in levels if x > 0))


def cmd_variance(args):
    """DATA.json: {"title", "alpha": [na], "beta": [nb], "cone_relative_variance": [na*nb]
    (alpha major; < 0: no irradiance), "alpha_edges", "beta_edges", "overlays": [{"label",
    "fraction": [bins, alpha major]}]}; writes OUT (.png/.svg/.pdf)."""
    if len(args) != 2:
        fail("usage: variance DATA.json OUT")
    d, out = load(args[0]), args[1]
    a, b = np.asarray(d["alpha"], float), np.asarray(d["beta"], float)
    v = np.asarray(d["cone_relative_variance"], float).reshape(len(a), len(b))
    v = np.where(v > 0, v, np.nan)
    fig, ax = plt.subplots(figsize=(6.8, 4.6))
    m = ax.pcolormesh(a, np.degrees(b), np.log10(v).T, shading="auto", cmap="viridis",
                      vmin=-6, vmax=1)
    cb = fig.colorbar(m, ax=ax)
    cb.set_label("log10 relative variance of one cone sample (projected: 0)")
    ax.plot(a, np.degrees(a), color="w", lw=0.8, ls="--")
    ax.plot(a, -np.degrees(a), color="w", lw=0.8, ls="--")
    ax.annotate("cap crosses the horizon between the dashed lines", (a[2], 3), color="w",
                fontsize=7)
    ae, be = np.asarray(d["alpha_edges"], float), np.asarray(d["beta_edges"], float)
    ac, bc = np.sqrt(ae[:-1] * ae[1:]), np.degrees(0.5 * (be[:-1] + be[1:]))
    colours = ["tab:red", "white", "tab:orange", "magenta", "cyan", "black"]
    handles = []
    for k, o in enumerate(d.get("overlays", [])):
        f = np.asarray(o["fraction"], float).reshape(len(ac), len(bc))
        col = colours[k % len(colours)]
        levels = mass_levels(f)
        if len(levels) >= 1 and f.max() > 0:
            ax.contour(ac, bc, f.T, levels=levels, colors=[col], linewidths=[1.0, 1.8][:len(levels)])
        handles.append(matplotlib.lines.Line2D([], [], color=col, label=o["label"]))
    ax.set_xscale("log")
    ax.set_xlim(a[0], a[-1])
    ax.set_ylim(-90, 90)
    ax.set_xlabel("cap angular radius alpha (rad)")
    ax.set_ylabel("cap centre elevation beta (degrees)")
    ax.set_title(d.get("title", ""), fontsize=8)
    if handles:
        ax.legend(handles=handles, fontsize=6.5, loc="lower right", framealpha=0.85,
                  title="set-ups: contours hold 50% (thick) / 90%", title_fontsize=6.5)
    fig.tight_layout()
    save(fig, out)


def cmd_batch(args):
    """JOBS.json: a list of argument lists, each run as one command (one Python start-up
    for the whole report)."""
    if len(args) != 1:
        fail("usage: batch JOBS.json")
    for job in load(args[0]):
        if not job or job[0] not in COMMANDS or job[0] == "batch":
            fail("bad job %r" % (job,))
        COMMANDS[job[0]](job[1:])


COMMANDS = {"map": cmd_map, "convergence": cmd_convergence, "errormaps": cmd_errormaps,
            "variance": cmd_variance, "batch": cmd_batch}


def main(argv):
    if len(argv) < 1 or argv[0] not in COMMANDS:
        fail("usage: nusselt_plots.py {%s} ARGS..." % "|".join(COMMANDS))
    COMMANDS[argv[0]](argv[1:])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
