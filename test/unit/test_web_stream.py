"""The web view hands each page the newest state only (view.Latest): a slow page skips states,
it never works through a queue of old ones."""
import threading
import time

from my_gurdy_description.web.view import Latest


def test_newest_state_only():
    latest = Latest()
    for k in range(5):
        latest.put(1, b'state %d' % k)
    seq, version, data = latest.get(0, timeout=1.0)
    assert (version, data) == (1, b'state 4')
    assert latest.get(seq, timeout=0.05)[2] is None     # nothing newer: times out
    latest.put(2, b'state 5')
    assert latest.get(seq, timeout=1.0)[1:] == (2, b'state 5')


def test_a_waiting_page_wakes_on_a_new_state_and_on_close():
    latest = Latest()
    got = []
    waiter = threading.Thread(target=lambda: got.append(latest.get(0, timeout=10.0)))
    waiter.start()
    time.sleep(0.05)
    latest.put(1, b'x')
    waiter.join(timeout=5)
    assert got and got[0][2] == b'x'
    seq = got[0][0]
    waiter = threading.Thread(target=lambda: got.append(latest.get(seq, timeout=10.0)))
    waiter.start()
    time.sleep(0.05)
    started = time.monotonic()
    latest.close()
    waiter.join(timeout=5)
    assert got[1][2] is None and time.monotonic() - started < 2.0
