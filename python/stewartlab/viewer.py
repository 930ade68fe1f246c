"""A 3-D view of one kept trial in the browser: one self-contained HTML page (three.js and
dygraphs inlined, no network at view time) with the base, the legs coloured by actuator force
(with its scale), the plate, the reference pose q_d as a ghost, a time slider with play/pause
and speed, the trial's controllers to choose from, and the position error plotted with a cursor
that follows the slider.

    import stewartlab.results as sr, stewartlab.viewer as sv
    sv.write_viewer(sr.open("results/paper.h5"), 0, "paper-trial0.html")

or `stewartlab-report F.h5 --out DIR --viewer`. The JavaScript libraries are Debian's
libjs-three (three.js r111, with its OrbitControls and Lut) and libjs-dygraphs, which
scripts/setup.sh installs. The page's own code is viewer_page/viewer.js.
"""
import base64
import html
import json
import os
import re

import numpy as np

from stewartlab.results import InputError

PAGE_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "viewer_page")
THREE_DIR = "/usr/share/javascript/three"
LIBRARIES = {
    "three": os.path.join(THREE_DIR, "three.min.js"),
    "orbit_controls": os.path.join(THREE_DIR, "examples", "js", "controls", "OrbitControls.js"),
    "lut": os.path.join(THREE_DIR, "examples", "js", "math", "Lut.js"),
    "dygraphs": "/usr/share/javascript/dygraphs/dygraph.min.js",
    "dygraphs_css": "/usr/share/javascript/dygraphs/dygraph.min.css",
}
# A 5 s run logged at 1 kHz has 5001 samples; the page keeps at most this many (evenly spaced,
# the first and the last always), which keeps it near 2 MB with five controllers.
MAX_SAMPLES = 2500


def _library(name):
    path = LIBRARIES[name]
    try:
        with open(path, encoding="utf-8") as stream:
            return stream.read()
    except FileNotFoundError:
        raise InputError(f"the viewer needs {path} (Debian packages libjs-three and "
                         "libjs-dygraphs; scripts/setup.sh installs them)") from None


def _packed(values):
    """float64 values as base64 (little-endian), decoded to a Float64Array by the page: exact
    numbers at a third of JSON's size."""
    return base64.b64encode(np.ascontiguousarray(values, dtype="<f8").tobytes()).decode("ascii")


def kept_rows(count, max_samples=MAX_SAMPLES):
    """Sample indices the page keeps: all, or evenly spaced with the first and last."""
    if count <= max_samples:
        return np.arange(count)
    return np.unique(np.linspace(0, count - 1, max_samples).round().astype(int))


def viewer_data(results, trial, controllers=None, max_samples=MAX_SAMPLES):
    """What the page draws, as a JSON-ready dict (arrays packed by `_packed`, row-major)."""
    signals = results.timeseries(trial, controllers)
    chosen = list(dict.fromkeys(signals["controller"]))
    axes = ["X", "Y", "Z", "alpha", "beta", "gamma"]
    legs = [f"leg{i}" for i in range(1, 7)]
    longest = max(chosen, key=lambda c: int((signals["controller"] == c).sum()))
    shared = signals[signals["controller"] == longest]
    rows = kept_rows(len(shared), max_samples)
    t = shared["t"].to_numpy()[rows]
    runs = {}
    peak = 0.0
    for c in chosen:
        run = signals[signals["controller"] == c]
        mine = rows[rows < len(run)]  # a run that ended early holds its last sample
        force = run[[f"force_{leg}" for leg in legs]].to_numpy()[mine]
        peak = max(peak, float(np.nanmax(np.abs(force))) if force.size else 0.0)
        runs[c] = {"samples": int(mine.size),
                   "q": _packed(run[[f"q_{a}" for a in axes]].to_numpy()[mine]),
                   "force": _packed(force),
                   "e": _packed(run[[f"e_{a}" for a in axes[:3]]].to_numpy()[mine]),
                   "status": str(results.status(c)[list(results.trial_ids).index(trial)])}
    return {
        "study": results.study, "trial": int(trial), "file": os.path.basename(results.path),
        "samples": int(rows.size), "rows": _packed(rows.astype(float)), "t": _packed(t),
        "q_des": _packed(shared[[f"q_des_{a}" for a in axes]].to_numpy()[rows]),
        "base_points": results.model.base_points.tolist(),
        "top_points": results.model.top_points.tolist(),
        "force_limit": max(peak, 1.0), "controllers": chosen, "runs": runs,
        "units": {"t": "s", "q": "m, rad", "force": "N", "e": "m"},
    }


def viewer_page(results, trial, controllers=None, max_samples=MAX_SAMPLES):
    """The page's HTML text."""
    with open(os.path.join(PAGE_DIR, "index.html"), encoding="utf-8") as stream:
        page = stream.read()
    with open(os.path.join(PAGE_DIR, "viewer.js"), encoding="utf-8") as stream:
        script = stream.read()
    data = viewer_data(results, trial, controllers, max_samples)
    # "</" inside inlined text would close its <script>; JSON escapes it as "<\/".
    payload = json.dumps(data).replace("</", "<\\/")
    parts = {
        "@TITLE@": html.escape(f"{data['study']}, trial {data['trial']}"),
        "@DYGRAPHS_CSS@": _library("dygraphs_css"),
        "@THREE@": _library("three"), "@ORBIT_CONTROLS@": _library("orbit_controls"),
        "@LUT@": _library("lut"), "@DYGRAPHS@": _library("dygraphs"),
        "@DATA@": payload, "@VIEWER@": script,
    }
    # One pass over the template alone, so that no inlined text is searched for markers.
    return re.sub(r"@[A-Z_]+@", lambda m: parts[m.group(0)], page)


def write_viewer(results, trial, out_path, controllers=None, max_samples=MAX_SAMPLES):
    """Writes the page for one kept trial (all its controllers unless `controllers`); returns
    out_path."""
    page = viewer_page(results, trial, controllers, max_samples)
    with open(out_path, "w", encoding="utf-8") as stream:
        stream.write(page)
    return out_path
