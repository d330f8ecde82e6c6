"""Ctrl-C stops a long render (and a report) within a second: a timer thread sends SIGINT to
this process during a render that would take minutes; KeyboardInterrupt follows, and the
module renders again afterwards. And other Python threads run while a render runs (the GIL
is released)."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import nusselt

pytestmark = [
    pytest.mark.skipif(not hasattr(nusselt, "render"), reason="module built without the renderer"),
    pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                       reason="signals reach Python on the main thread only"),
]

DELAY = 0.5  # seconds into the render


@pytest.fixture
def interrupt_later():
    """Calls interrupt_later() to send SIGINT DELAY seconds from now; yields when it was sent."""
    # A process started with SIGINT ignored (a background job) keeps it ignored: put Python's
    # own handler in place for the test, as an interactive session has it.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    sent = []
    timers = []

    def start():
        def fire():
            sent.append(time.monotonic())
            os.kill(os.getpid(), signal.SIGINT)
        timers.append(threading.Timer(DELAY, fire))
        timers[-1].start()
        return sent

    yield start
    for t in timers:
        t.cancel()
        t.join()
    signal.signal(signal.SIGINT, previous)


def test_render_stops_within_a_second(interrupt_later):
    sent = interrupt_later()
    # 64 x 64 pixels x 65536 samples: minutes of work on any machine this runs on
    with pytest.raises(KeyboardInterrupt):
        nusselt.render(None, spp=1 << 16, width=64, height=64)
    stopped = time.monotonic()
    assert sent, "the render ended before the interrupt"
    assert stopped - sent[0] < 1.0, f"stopped {stopped - sent[0]:.2f} s after SIGINT"
    small = nusselt.render(None, spp=1, width=8, height=8)
    assert small.shape == (8, 8, 3)


def test_report_stops_within_a_second(interrupt_later, tmp_path):
    sent = interrupt_later()
    with pytest.raises(KeyboardInterrupt):
        nusselt.report(None, output_dir=str(tmp_path / "report"), spp_list=[1],
                       reference_spp=1 << 16, width=64, height=64, plots=False,
                       progress=False)
    stopped = time.monotonic()
    assert sent and stopped - sent[0] < 1.0



def test_other_threads_run_during_a_render():
    # The GIL is released while rendering: this thread keeps ticking while another renders
    # (from a thread that is not the main one, where no signal reaches the render).
    done = threading.Event()
    took = []

    def work():
        t0 = time.monotonic()
        nusselt.render(None, spp=256, width=64, height=64)
        took.append(time.monotonic() - t0)
        done.set()

    worker = threading.Thread(target=work)
    ticks = [time.monotonic()]
    worker.start()
    while not done.wait(0.002):
        ticks.append(time.monotonic())
    worker.join()
    ticks.append(time.monotonic())
    longest = np.diff(ticks).max()
    assert longest < 0.25 * took[0], (longest, took[0])  # held, it would be all of took
