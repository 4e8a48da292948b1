#!/usr/bin/python3
"""Check RESULTS_DIR/index.html in a real headless browser (Debian's chromium + chromedriver).

  /usr/bin/python3 tests/page/test_page.py RESULTS_DIR SCREENSHOT_PNG
      [--expect-videos 2] [--video-seconds 20] [--timeout 60]

Runs tools/make_page.py on RESULTS_DIR, serves the folder on a localhost port, opens
index.html at 1 400 px and checks: every <img> loaded (complete, naturalWidth > 0) and there is
one per figure in figures/captions.json (and per leaderboard, sweep, tuning and run-time
figure); no table is wider than the page, with every <details> opened; the page opens with
the leaderboard and its verdict as leaderboard.json has it; the comparison table has a row
per controller and the validate table a row per check; the run-time table (or 'not
measured in this run'); exactly
--expect-videos <video> elements (a note for each absent one), each reaching
readyState >= 2 with a duration within one frame (1/30 s) of --video-seconds; no SEVERE
console entries.  Saves a full-page screenshot to SCREENSHOT_PNG.  Exits 1 with one line per
failure; chromium is always shut down, and the whole test is bounded by --timeout.
"""
import argparse
import base64
import glob
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer

HERE = os.path.dirname(os.path.abspath(__file__))
MAKE_PAGE = os.path.join(HERE, "..", "..", "tools", "make_page.py")
FRAME = 1 / 30 + 2e-3  # s: duration tolerance, one frame at 30 fps (+ rounding)
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
                  "--mute-audio", "--autoplay-policy=no-user-gesture-required",
                  "--window-size=1400,1000"]


def fail(msg):
    print(f"test_page: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


# ------------------------------------------------------------------ a static server with Range
class _Slice:
    """A file object that reads at most n bytes (the body of a 206 response)."""

    def __init__(self, f, n):
        self.f, self.left = f, n

    def read(self, size=-1):
        size = self.left if size < 0 else min(size, self.left)
        data = self.f.read(size)
        self.left -= len(data)
        return data

    def close(self):
        self.f.close()


class Handler(SimpleHTTPRequestHandler):
    """http.server's file handler plus byte ranges (what <video> asks for)."""

    def log_message(self, *args):
        pass

    def send_head(self):
        path = self.translate_path(self.path)
        m = re.fullmatch(r"bytes=(\d+)-(\d*)", self.headers.get("Range", "").strip())
        if not (m and os.path.isfile(path)):
            return super().send_head()
        size = os.path.getsize(path)
        start, end = int(m[1]), min(int(m[2] or size - 1), size - 1)
        if start >= size or end < start:
            self.send_error(416)
            return None
        f = open(path, "rb")
        f.seek(start)
        self.send_response(206)
        self.send_header("Content-Type", self.guess_type(path))
        self.send_header("Content-Range", f"bytes {start}-{end}/{size}")
        self.send_header("Content-Length", str(end - start + 1))
        self.send_header("Accept-Ranges", "bytes")
        self.end_headers()
        return _Slice(f, end - start + 1)


class Server(ThreadingHTTPServer):
    daemon_threads = True

    def handle_error(self, request, client_address):
        if not isinstance(sys.exc_info()[1], ConnectionError):  # the browser dropped a fetch
            super().handle_error(request, client_address)


# ------------------------------------------------------------------ chromium clean-up
def pids_using(profile_dir):
    """Pids of the processes started with our unique --user-data-dir (the chromium tree)."""
    pids = []
    for p in os.listdir("/proc"):
        if p.isdigit():
            try:
                with open(f"/proc/{p}/cmdline", "rb") as f:
                    if profile_dir.encode() in f.read():
                        pids.append(int(p))
            except OSError:
                pass
    return pids


def kill_browser(service, profile_dir):
    svc = getattr(service, "process", None)  # chromedriver, once started
    for pid in pids_using(profile_dir) + ([svc.pid] if svc and svc.poll() is None else []):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


# ------------------------------------------------------------------ the checks
def check_page(driver, base, args, errors):
    results = args.results_dir
    driver.get(base + "/index.html")
    deadline = time.monotonic() + 15
    while driver.execute_script("return document.readyState") != "complete":
        if time.monotonic() > deadline:
            errors.append("index.html did not finish loading within 15 s")
            return
        time.sleep(0.1)

    imgs = driver.execute_script(
        "return [...document.images].map(i => [i.getAttribute('src'), i.complete, i.naturalWidth])")
    for src, complete, width in imgs:
        if not (complete and width > 0):
            errors.append(f"image {src} did not load (complete={complete}, naturalWidth={width})")
    captions = os.path.join(results, "figures", "captions.json")
    if os.path.exists(captions):
        with open(captions) as f:
            nfig = len(json.load(f)["figures"])
        # and the first figure of each sweep report
        for sweep_figs in glob.glob(os.path.join(results, "sweeps", "*", "figures.json")):
            with open(sweep_figs) as f:
                nfig += min(1, len(json.load(f)))
        # and the tuning's convergence figure, when make tune wrote one
        nfig += os.path.exists(os.path.join(results, "tuned", "convergence.png"))
        # and the run-time figure, and each leaderboard's figures
        nfig += os.path.exists(os.path.join(results, "bench_ratios.png"))
        for board in shown_leaderboards(results):
            with open(os.path.join(os.path.dirname(board), "figures.json")) as f:
                nfig += len(json.load(f))
        if len(imgs) != nfig:
            errors.append(f"{len(imgs)} <img> on the page, {captions} and the sweep "
                          f"reports list {nfig} figures")
    nsweeps = len(glob.glob(os.path.join(results, "sweeps", "*", "report.json")))
    tables = driver.execute_script(
        "return document.querySelectorAll('#sweeps details.sweep table').length")
    if nsweeps and tables < 2 * nsweeps:  # a metric's table and P(improvement) at least
        errors.append(f"{nsweeps} sweep reports but {tables} sweep tables on the page")
    print(f"test_page: {len(imgs)} images checked")

    check_widths(driver, errors)
    check_leaderboard(driver, results, errors)

    with open(os.path.join(results, "summary.json")) as f:
        ncontrollers = len({r["controller"] for r in json.load(f)["runs"]})
    rows = driver.execute_script("return document.querySelectorAll('table.compare tr').length")
    if rows != ncontrollers + 2:  # two heading rows
        errors.append(f"comparison table has {rows - 2} controller rows, expected {ncontrollers}")
    tuned_summary = os.path.join(results, "tuned-gains", "summary.json")
    if os.path.exists(tuned_summary):
        with open(tuned_summary) as f:
            truns = json.load(f)["runs"]
        ntuned = len({r["controller"] for r in truns})
        nscen = len({r["scenario"] for r in truns})
        # a heading row, then a default and a tuned row per scenario; a column per controller
        trows = driver.execute_script(
            "return document.querySelectorAll('#tuned table.tuned tr').length")
        tcols = driver.execute_script(
            "return document.querySelectorAll('#tuned table.tuned tr:first-child th').length")
        if trows != 2 * nscen + 1 or tcols != ntuned + 2:
            errors.append(f"tuned table has {trows} rows and {tcols} heading cells, expected "
                          f"{2 * nscen + 1} rows ({nscen} scenarios) and {ntuned + 2} "
                          f"({ntuned} controllers)")
    bold_timing = driver.execute_script("""
        const heads = [...document.querySelectorAll('table.compare tr:nth-child(2) th')]
            .map(t => t.innerText);
        let n = 0;
        for (const tr of document.querySelectorAll('table.compare tr'))
          [...tr.querySelectorAll('td')].forEach((td, i) => {
            if (td.classList.contains('best') && (heads[i] || '').startsWith('ns/step')) n++;
          });
        return n;""")
    if bold_timing:
        errors.append(f"{bold_timing} ns/step cells are bolded as best; timing is not ranked")
    rpath = os.path.join(results, "robustness", "summary.json")
    if os.path.exists(rpath):
        with open(rpath) as f:
            nrobust = len({r["controller"] for r in json.load(f)["runs"]})
        rows = driver.execute_script("return document.querySelectorAll('table.robust tr').length")
        if rows != nrobust + 1:
            errors.append(f"robustness table has {rows - 1} rows, {rpath} has {nrobust} "
                          "controllers")
    vpath = os.path.join(results, "validate.json")
    if os.path.exists(vpath):
        with open(vpath) as f:
            nchecks = len(json.load(f)["checks"])
        rows = driver.execute_script("return document.querySelectorAll('table.validate tr').length")
        if rows != nchecks + 1:
            errors.append(f"validate table has {rows - 1} rows, validate.json has {nchecks} checks")

    text = driver.execute_script("return document.body.innerText")
    bench = os.path.join(results, "bench.md")
    if os.path.exists(bench):
        with open(bench, encoding="utf-8") as f:
            has_table = "|" in f.read()
        if has_table and not driver.execute_script(
                "return document.querySelector('#runtime table') !== null"):
            errors.append("bench.md has a table but the run-time section shows none")
    elif "not measured in this run" not in text:
        errors.append("no bench.md, but the page does not say 'not measured in this run'")

    nvid = driver.execute_script("return document.querySelectorAll('video').length")
    absent = text.count("was not rendered in this run")
    if nvid + absent != 2:
        errors.append(f"{nvid} videos and {absent} 'not rendered' notes: expected 2 in all")
    if nvid != args.expect_videos:
        errors.append(f"{nvid} <video> elements on the page, expected {args.expect_videos}")
    for k in range(nvid):
        state = wait_video(driver, k, deadline=time.monotonic() + 20)
        src, ready, duration, err = state
        if err is not None:
            errors.append(f"video {src}: media error code {err}")
        elif ready < 2:
            errors.append(f"video {src}: readyState {ready} < 2 after 20 s")
        elif duration is None or abs(duration - args.video_seconds) > FRAME:
            errors.append(f"video {src}: duration {duration} s, expected "
                          f"{args.video_seconds} ± {FRAME:.3f} s")
        else:
            print(f"test_page: video {src}: readyState {ready}, duration {duration:.3f} s")

    for entry in driver.get_log("browser"):
        if entry.get("level") == "SEVERE":
            errors.append(f"console error: {entry.get('message')}")


def shown_leaderboards(results):
    """make_page's rule: per plant its full leaderboard, else its '-quick' one."""
    found = {}
    for path in sorted(glob.glob(os.path.join(results, "leaderboard", "*", "leaderboard.json"))):
        name = os.path.basename(os.path.dirname(path))
        plant = name.removesuffix("-quick")
        if plant not in found or name == plant:
            found[plant] = path
    return list(found.values())


def check_widths(driver, errors):
    """No table wider than the page at this window size, with every <details> open (what a
    reader who unfolds them sees): each table inside the body's content box."""
    wide = driver.execute_script("""
        document.querySelectorAll('details').forEach(d => { d.open = true; });
        const body = document.body, style = getComputedStyle(body);
        const box = body.getBoundingClientRect();
        const left = box.left + parseFloat(style.paddingLeft) - 0.5;
        const right = Math.min(box.right - parseFloat(style.paddingRight),
                               document.documentElement.clientWidth) + 0.5;
        const out = [];
        document.querySelectorAll('table').forEach(t => {
          const r = t.getBoundingClientRect();
          if (r.left < left || r.right > right) {
            const section = t.closest('section');
            out.push(`table.${t.className || '?'} in #${section ? section.id : '?'}: ` +
                     `${Math.round(r.width)} px from ${Math.round(r.left)} to ` +
                     `${Math.round(r.right)}, the page's column is ${Math.round(left)} to ` +
                     `${Math.round(right)}`);
          }
        });
        document.querySelectorAll('details').forEach(d => { d.open = false; });
        return [out, document.querySelectorAll('table').length,
                document.documentElement.clientWidth];""")
    out, ntables, width = wide
    errors += [f"wider than the page: {w}" for w in out]
    print(f"test_page: {ntables} tables within the page at {width} px")


def check_leaderboard(driver, results, errors):
    """The page opens with the leaderboard, each with the verdict leaderboard.json holds."""
    boards = shown_leaderboards(results)
    first = driver.execute_script("return document.querySelector('section').id")
    if first != "leaderboard":
        errors.append(f"the page's first section is #{first}, not #leaderboard")
    verdicts = driver.execute_script(
        "return [...document.querySelectorAll('#leaderboard p.verdict')].map(p => p.innerText)")
    want = []
    for path in boards:
        with open(path, encoding="utf-8") as f:
            want.append(json.load(f)["verdict"])
    if sorted(v.strip() for v in verdicts) != sorted(w.strip() for w in want):
        errors.append(f"{len(verdicts)} verdicts on the page, {len(want)} leaderboards; or a "
                      "verdict differs from its leaderboard.json")
    profiles = driver.execute_script(
        "return document.querySelectorAll(\"#leaderboard img[src$='profile.png']\").length")
    if boards and profiles != len(boards):
        errors.append(f"{profiles} profile figures in #leaderboard, {len(boards)} leaderboards")


def wait_video(driver, k, deadline):
    """Poll video k until readyState >= 2 or an error; nudge it with a muted play() if it
    stays at metadata (preload='metadata' lets a browser stop at readyState 1)."""
    js = ("const v = document.querySelectorAll('video')[arguments[0]];"
          "if (arguments[1] && v.readyState < 2) { v.muted = true; v.preload = 'auto';"
          "  v.play().then(() => v.pause()).catch(() => {}); }"
          "return [v.getAttribute('src'), v.readyState,"
          "        isFinite(v.duration) ? v.duration : null, v.error ? v.error.code : null];")
    start = time.monotonic()
    while True:
        nudge = time.monotonic() - start > 3
        state = driver.execute_script(js, k, nudge)
        if state[1] >= 2 or state[3] is not None or time.monotonic() > deadline:
            return state
        time.sleep(0.2)


def screenshot(driver, path):
    m = driver.execute_cdp_cmd("Page.getLayoutMetrics", {})["cssContentSize"]
    shot = driver.execute_cdp_cmd("Page.captureScreenshot", {
        "format": "png", "captureBeyondViewport": True,
        "clip": {"x": 0, "y": 0, "width": m["width"], "height": m["height"], "scale": 1}})
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path + ".tmp", "wb") as f:
        f.write(base64.b64decode(shot["data"]))
    os.replace(path + ".tmp", path)
    print(f"test_page: screenshot {path} ({m['width']:.0f}×{m['height']:.0f} px)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results_dir", metavar="RESULTS_DIR")
    ap.add_argument("screenshot", metavar="SCREENSHOT_PNG")
    ap.add_argument("--expect-videos", type=int, default=2, help="number of <video> (default 2)")
    ap.add_argument("--video-seconds", type=float, default=20.0,
                    help="expected duration of each video [s] (default 20)")
    ap.add_argument("--timeout", type=float, default=60.0, help="whole-test bound [s] (default 60)")
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    ap.add_argument("--chromedriver", default="/usr/bin/chromedriver")
    args = ap.parse_args()

    r = subprocess.run([sys.executable, MAKE_PAGE, args.results_dir], capture_output=True,
                       text=True, timeout=args.timeout)
    if r.returncode != 0:
        fail(f"make_page.py exited {r.returncode}: {r.stderr.strip()}")
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        fail("python3-selenium is not installed (run make deps)")
    for exe in (args.chromium, args.chromedriver):
        if not shutil.which(exe):
            fail(f"{exe} not found (run make deps)")

    server = Server(("127.0.0.1", 0),
                    lambda *a: Handler(*a, directory=os.path.abspath(args.results_dir)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}"
    profile = tempfile.mkdtemp(prefix="rfptbench-chromium-")
    service, driver = Service(args.chromedriver), None

    def watchdog():
        print(f"test_page: FAIL: timed out after {args.timeout:g} s", file=sys.stderr)
        kill_browser(service, profile)
        shutil.rmtree(profile, ignore_errors=True)
        os._exit(1)

    timer = threading.Timer(args.timeout, watchdog)
    timer.daemon = True
    timer.start()
    errors = []
    try:
        opts = webdriver.ChromeOptions()
        opts.binary_location = args.chromium
        for flag in CHROMIUM_FLAGS + [f"--user-data-dir={profile}"]:
            opts.add_argument(flag)
        opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        driver = webdriver.Chrome(service=service, options=opts)
        driver.set_page_load_timeout(30)
        check_page(driver, base, args, errors)
        screenshot(driver, args.screenshot)
    except Exception as e:  # selenium errors: report them as a failure, not a traceback
        first_line = (str(e).strip().splitlines() or [""])[0]
        errors.append(f"{type(e).__name__}: {first_line}")
    finally:
        if driver is not None:
            try:
                driver.quit()
            except Exception:
                pass
        kill_browser(service, profile)
        timer.cancel()
        server.shutdown()
        shutil.rmtree(profile, ignore_errors=True)
    for e in errors:
        print(f"test_page: FAIL: {e}", file=sys.stderr)
    if errors:
        return 1
    print(f"test_page: OK {os.path.join(args.results_dir, 'index.html')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
