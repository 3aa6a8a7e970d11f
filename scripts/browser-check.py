#!/usr/bin/env python3
"""Loads flapfarm reports in headless Chromium as a reader would, and checks them.

Runs every shipped study (studies/*.toml) at a coarse setting into OUT/runs, compares two of its
runs (flapfarm compare), then loads each report.html, the comparison and the index page in
Chromium and fails when
  - the page logs anything to the console (the reports hold no scripts, so any message is an
    error: an uncaught exception, a failed resource) or a resource fails to load,
  - a figure is drawn with zero width or height, or its drawing is empty,
  - the page does not open with its headline figure (a <figure> before the headline numbers),
  - the page is wider than a laptop's window (1280 px: a horizontal scroll bar).
Screenshots of every page go to OUT/screenshots (kept as the test's artefacts).

Usage: browser-check.py --flapfarm BUILD/studies/flapfarm --source SOURCE_DIR --out DIR
Exit code 0 when every page passes, 1 otherwise (each failure printed).
"""

import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import time

# Coarse settings so that all shipped studies run in a couple of minutes on two cores: 3 m panels
# (the BEM), few separations and periods; the report's layout does not depend on the mesh.
COARSE = {
    "pacwave_resource": [],
    "array_layout": [],  # coarse as shipped (about 15 s)
    "flap_coefficients": ["flap.panel_size_m=3.0", "sweep.periods_s=[6.0,8.0,10.0,12.0]",
                          "sweep.separations_m=[10.0,33.0,45.0]"],
    "torque_forced": ["flap.panel_size_m=3.0", "torque_forced.separations_m=[10.0,45.0]",
                      "torque_forced.periods_s=[7.5,9.5]",
                      "torque_forced.torque_amplitudes_n_m=[0.6e6,1.2e6]"],
    "wave_forced": ["flap.panel_size_m=3.0", "wave_forced.separations_m=[10.0,70.0]",
                    "wave_forced.periods_s=[7.5,9.5,11.5]"],
    "heading": ["flap.panel_size_m=3.0", "heading_sweep.headings_deg=[0.0,15.0,30.0,45.0]"],
    "aep_separation": ["flap.panel_size_m=3.0", "aep.separations_m=[10.0,33.0,45.0,86.0]",
                       "aep.irregular_frequencies=10"],
    "platform_mooring": ["flap.panel_size_m=3.0", "loads.separations_m=[10.0,45.0,90.0]"],
    # The seed's regular-wave AEP: the report's layout is the same whichever AEP the optimiser
    # integrates, and the irregular one (the shipped study's) costs minutes even coarse; it is
    # pinned by OptimisePacwaveStudy.FindsTheOptimumAndTracesTheFronts.
    "optimise_pacwave": ["flap.panel_size_m=3.0", 'objectives.aep_method="regular_seed"',
                         "optimise.build_separations_m=[10.0,29.0,48.0,67.0,86.0]",
                         "optimise.held_out_separations_m=[40.0]", "optimise.check_gradients=false",
                         "pareto.points=3", "global.max_evaluations=60", "global.local_starts=2"],
    "optimum_separation": [
        "flap.panel_size_m=3.0", 'optimum_separation.site_climates=["pacwave_south"]',
        "optimum_separation.window_te_s=[7.5,11.5]",
        "optimum_separation.synthetic_periods_s=[7.5,9.5,11.5]",
        "optimum_separation.synthetic_peak_periods_s=[8.5,10.5]",
        "optimum_separation.synthetic_spreads=[0.1]", "optimum_separation.synthetic_heights_m=[2.0]",
        "optimum_separation.build_separations_m=[10.0,29.0,48.0,67.0,86.0]",
        "optimum_separation.held_out_separations_m=[40.0]", "optimum_separation.scan_points=20",
        "global.max_evaluations=60", "global.local_starts=2"],
}

# Laptop window used for the checks and the screenshots [px].
WINDOW = (1280, 2200)

PROBE = """
<script>
(function () {
  var problems = [];
  window.addEventListener('error', function (e) {
    var t = e.target;
    if (t && t !== window && (t.src || t.href)) problems.push('failed to load ' + (t.src || t.href));
    else problems.push('uncaught: ' + (e.message || e));
  }, true);
  function check() {
    var figures = [];
    document.querySelectorAll('figure').forEach(function (f) {
      var svg = f.querySelector('svg');
      var r = svg ? svg.getBoundingClientRect() : {width: 0, height: 0};
      var box = {width: 0, height: 0};
      try { if (svg) box = svg.getBBox(); } catch (err) { problems.push('getBBox: ' + err); }
      figures.push({id: f.id, width: r.width, height: r.height, drawn_width: box.width,
                    drawn_height: box.height, elements: svg ? svg.querySelectorAll('*').length : 0});
    });
    var first = document.querySelector('figure');
    var numbers = null;
    document.querySelectorAll('h2').forEach(function (h) {
      if (!numbers && /Headline numbers/.test(h.textContent)) numbers = h;
    });
    var opens = !!first && (!numbers ||
        !!(first.compareDocumentPosition(numbers) & Node.DOCUMENT_POSITION_FOLLOWING));
    document.body.setAttribute('data-browser-check', JSON.stringify({
      figures: figures, problems: problems, opens_with_figure: opens,
      first_figure: first ? first.id : '', scroll_width: document.documentElement.scrollWidth,
      window_width: window.innerWidth}));
  }
  if (document.readyState === 'complete') check(); else window.addEventListener('load', check);
})();
</script>
"""


def chromium_binary():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def chromium(binary, args, timeout=120):
    base = [binary, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--no-first-run", "--disable-extensions", "--enable-logging=stderr", "--v=0",
            "--window-size=%d,%d" % WINDOW]
    return subprocess.run(base + args, capture_output=True, text=True, timeout=timeout)


def console_lines(stderr):
    return [line for line in stderr.splitlines() if ":CONSOLE" in line]


def check_page(binary, html, screenshot, expect_figures=True):
    """Returns a list of problems of the page `html`; writes its screenshot."""
    problems = []
    folder = os.path.dirname(os.path.abspath(html))
    probe = os.path.join(folder, ".browser-check.html")
    with open(html, encoding="utf-8") as f:
        page = f.read()
    with open(probe, "w", encoding="utf-8") as f:
        # In the head, so that the probe sees resources that fail while the body loads.
        f.write(page.replace("<head>", "<head>" + PROBE, 1) if "<head>" in page else PROBE + page)
    try:
        run = chromium(binary, ["--virtual-time-budget=3000", "--dump-dom", "file://" + probe])
    finally:
        os.remove(probe)
    for line in console_lines(run.stderr):
        problems.append("console: " + line.split("CONSOLE", 1)[1])
    match = re.search(r'data-browser-check="([^"]*)"', run.stdout)
    if not match:
        return problems + ["the page did not finish loading (no probe result; chromium exit %d)"
                           % run.returncode], ""
    raw = (match.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">")
           .replace("&amp;", "&"))
    result = json.loads(raw)
    problems += result["problems"]
    if expect_figures:
        if not result["figures"]:
            problems.append("no figure")
        elif not result["opens_with_figure"]:
            problems.append("does not open with its headline figure")
    for fig in result["figures"]:
        if fig["width"] <= 0 or fig["height"] <= 0:
            problems.append("figure %s drawn with size %gx%g" % (fig["id"], fig["width"],
                                                                 fig["height"]))
        if fig["drawn_width"] <= 0 or fig["drawn_height"] <= 0 or fig["elements"] < 3:
            problems.append("figure %s has an empty drawing" % fig["id"])
    if result["scroll_width"] > result["window_width"] + 1:
        problems.append("wider than a %d px window: %d px" % (result["window_width"],
                                                              result["scroll_width"]))
    shot = chromium(binary, ["--screenshot=" + screenshot, "file://" + os.path.abspath(html)])
    for line in console_lines(shot.stderr):
        problems.append("console: " + line.split("CONSOLE", 1)[1])
    if not os.path.exists(screenshot) or os.path.getsize(screenshot) == 0:
        problems.append("no screenshot")
    return problems, result.get("first_figure", "")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--flapfarm", required=True)
    parser.add_argument("--source", required=True, help="the project's top folder")
    parser.add_argument("--out", required=True, help="folder for the runs and the screenshots")
    parser.add_argument("--study", action="append", help="only this study (repeatable)")
    args = parser.parse_args()
    binary = chromium_binary()
    if binary is None:
        print("browser-check: chromium not found; it is in scripts/debian-packages.txt "
              "(run scripts/install-deps.sh)")
        return 1
    runs = os.path.join(args.out, "runs")
    shots = os.path.join(args.out, "screenshots")
    os.makedirs(runs, exist_ok=True)
    shutil.rmtree(shots, ignore_errors=True)
    os.makedirs(shots)
    cache = os.path.join(args.out, "bem_cache")
    failures = []
    studies = sorted(glob.glob(os.path.join(args.source, "studies", "*.toml")))
    pages = []
    for study in studies:
        name = os.path.splitext(os.path.basename(study))[0]
        if args.study and name not in args.study:
            continue
        command = [args.flapfarm, "run", study, "--out", os.path.join(runs, name), "--replace",
                   "--cache", cache]
        for s in COARSE.get(name, []):
            command += ["--set", s]
        start = time.time()
        run = subprocess.run(command, capture_output=True, text=True)
        print("%-20s run in %5.1f s (exit %d)" % (name, time.time() - start, run.returncode))
        if run.returncode != 0:
            failures.append("%s: flapfarm run failed (exit %d): %s" % (name, run.returncode,
                                                                       run.stderr[-2000:]))
            continue
        pages.append((name, os.path.join(runs, name, "report.html"), True))
    # A comparison of two runs and the index of the runs folder are pages too.
    opt = os.path.join(runs, "optimise_pacwave")
    if os.path.isdir(opt):
        compare_out = os.path.join(runs, "compare_optimise")
        run = subprocess.run([args.flapfarm, "compare", opt, opt, "--out", compare_out,
                              "--replace"], capture_output=True, text=True)
        if run.returncode != 0:
            failures.append("flapfarm compare failed: " + run.stderr[-2000:])
        else:
            pages.append(("compare_optimise", os.path.join(compare_out, "report.html"), True))
    if os.path.exists(os.path.join(runs, "index.html")):
        pages.append(("index", os.path.join(runs, "index.html"), False))
    elif not args.study:
        failures.append("no index.html in " + runs)
    for name, html, figures in pages:
        shot = os.path.join(shots, name + ".png")
        problems, first = check_page(binary, html, shot, figures)
        print("%-20s %s%s" % (name, "ok" if not problems else "FAILED",
                              " (opens with " + first + ")" if first else ""))
        failures += ["%s: %s" % (name, p) for p in problems]
    for f in failures:
        print("browser-check: " + f)
    print("screenshots: " + shots)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
