"""The 3-D viewer page (stewartlab.viewer) in a real browser: headless Chromium, driven by
Selenium, loads the page from disk with no network; the test fails on any console error, checks
that the canvas drew (not blank, and changed when the time slider moved), and that the plate's
drawn joints at a chosen sample are where the file's pose puts them (stewartlab.kinematics,
SciPy's rotation: a second formulation of the same transform). The screenshots are kept in
STEWARTLAB_ARTIFACT_DIR (the build's tests/artifacts) for a person to look at."""
import io
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from PIL import Image

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "python"))
import stewartlab.results as sr  # noqa: E402
import stewartlab.viewer as sv  # noqa: E402
from stewartlab.kinematics import top_joints  # noqa: E402

STUDY = os.path.join(SOURCE, "tests", "data", "plate-study.toml")
REPORT = os.path.join(SOURCE, "apps", "report", "stewartlab-report")
ARTIFACTS = os.environ.get("STEWARTLAB_ARTIFACT_DIR") or tempfile.gettempdir()
CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"
# Headless without a GPU: WebGL on SwiftShader; no background connections on a closed network.
CHROMIUM_FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                  "--enable-unsafe-swiftshader", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run",
                  "--disable-default-apps", "--window-size=1400,800"]


def browser():
    """A headless Chromium under chromedriver, or a clear failure naming what is missing (the
    set-up script installs all three)."""
    missing = [path for path in (CHROMIUM, CHROMEDRIVER) if not os.path.exists(path)]
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        missing.append("python3-selenium")
    if missing:
        raise AssertionError(f"the viewer test needs {', '.join(missing)} (Debian packages "
                             "chromium, chromium-driver, python3-selenium: scripts/setup.sh)")
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    options.add_argument("--user-data-dir=" + tempfile.mkdtemp(prefix="viewer-chromium-"))
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)


def canvas_png(driver):
    return driver.find_element("css selector", "#scene canvas").screenshot_as_png


def pixels(png):
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)


class ViewerTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.path = os.path.join(cls.tmp.name, "plate.h5")
        done = subprocess.run([CLI, "study", STUDY, "--out", cls.path, "--trials", "2",
                               "--set", "run.duration=1.0", "--quiet"],
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        cls.results = sr.open(cls.path)
        cls.page = sv.write_viewer(cls.results, 1, os.path.join(cls.tmp.name, "viewer.html"))
        cls.driver = browser()
        cls.driver.set_page_load_timeout(120)
        cls.driver.get("file://" + cls.page)
        cls.driver.set_script_timeout(60)
        cls.driver.execute_async_script("""
            const done = arguments[arguments.length - 1];
            (function wait() { window.stewartlabViewer ? done() : setTimeout(wait, 50); })();""")

    @classmethod
    def tearDownClass(cls):
        cls.driver.quit()
        cls.tmp.cleanup()

    def run_js(self, script, *args):
        return self.driver.execute_script(script, *args)

    def console_errors(self):
        return [entry for entry in self.driver.get_log("browser")
                if entry["level"] in ("SEVERE", "ERROR")]

    def keep(self, png, name):
        os.makedirs(ARTIFACTS, exist_ok=True)
        with open(os.path.join(ARTIFACTS, name), "wb") as stream:
            stream.write(png)

    def move_slider(self, sample):
        """As a user would: the range input's value, then its input event."""
        self.run_js("""const s = document.getElementById('time'); s.value = arguments[0];
                       s.dispatchEvent(new Event('input'));""", sample)

    def test_1_page_loads_with_no_console_error(self):
        self.assertEqual(self.console_errors(), [])
        self.assertEqual(self.run_js("return window.stewartlabViewer.controllers"),
                         self.results.controllers)
        self.assertEqual(self.run_js("return document.querySelectorAll('#fatal').length"), 0)

    def test_2_canvas_draws_and_changes_with_the_slider(self):
        self.move_slider(0)
        first = canvas_png(self.driver)
        image = pixels(first)
        colours = np.unique(image.reshape(-1, 3), axis=0)
        self.assertGreater(len(colours), 50, "the canvas looks blank")
        self.assertLess(np.mean(np.all(image == 255, axis=-1)), 0.98)
        self.move_slider(self.run_js("return window.stewartlabViewer.samples") - 1)
        last = canvas_png(self.driver)
        changed = np.mean(np.any(pixels(last) != image, axis=-1))
        self.assertGreater(changed, 0.001, "the canvas did not change when the slider moved")
        self.keep(first, "viewer-start.png")
        self.keep(last, "viewer-end.png")
        self.keep(self.driver.get_screenshot_as_png(), "viewer-page.png")
        self.assertEqual(self.console_errors(), [])

    def test_3_drawn_plate_is_the_file_s_pose(self):
        signals = self.results.timeseries(1)
        axes = ["X", "Y", "Z", "alpha", "beta", "gamma"]
        rows = sv.kept_rows(int((signals["controller"] == self.results.controllers[0]).sum()))
        for controller in self.results.controllers:
            self.run_js("window.stewartlabViewer.setController(arguments[0])", controller)
            run = signals[signals["controller"] == controller]
            for k in (0, len(rows) // 3, len(rows) - 1):
                self.move_slider(k)
                drawn = np.array(self.run_js("return window.stewartlabViewer.drawnTopJoints()"))
                q = run[[f"q_{a}" for a in axes]].to_numpy()[rows[k]]
                np.testing.assert_allclose(drawn, top_joints(self.results.model, q), rtol=0,
                                           atol=1e-9, err_msg=f"{controller}, sample {k}")
                self.assertAlmostEqual(self.run_js("return window.stewartlabViewer.time()"),
                                       float(run["t"].to_numpy()[rows[k]]), places=12)
        self.assertEqual(self.console_errors(), [])

    def test_4_the_report_writes_and_links_the_page(self):
        out = os.path.join(self.tmp.name, "report")
        done = subprocess.run([REPORT, self.path, "--out", out, "--viewer"],
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertTrue(os.path.exists(os.path.join(out, "viewer-trial0.html")))
        with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
            self.assertIn("href='viewer-trial0.html'", stream.read())

    def test_5_a_page_needs_no_network(self):
        with open(self.page, encoding="utf-8") as stream:
            text = stream.read()
        for needle in ("src=\"http", "src='http", "href=\"http", "<script src"):
            self.assertNotIn(needle, text)


class ViewerInputTest(unittest.TestCase):
    def test_a_trial_without_signals_is_an_input_error(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "f.h5")
            done = subprocess.run([CLI, "study", STUDY, "--out", path, "--trials", "2",
                                   "--timeseries", "1", "--quiet"], capture_output=True,
                                  text=True, timeout=300)
            self.assertEqual(done.returncode, 0, done.stderr)
            with self.assertRaisesRegex(sr.InputError, "no signals of trial 1"):
                sv.write_viewer(sr.open(path), 1, os.path.join(tmp, "v.html"))


if __name__ == "__main__":
    unittest.main()
