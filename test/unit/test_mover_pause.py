"""The mover's move time stands still while the robot recovers."""
from my_gurdy_description.gait.pause import PauseTimer


def test_time_stands_still_while_paused():
    t = PauseTimer()
    assert t.time(5.0) == 5.0 and not t.paused
    t.set(True, 6.0)
    assert t.paused
    assert t.time(6.5) == 6.0 and t.time(9.0) == 6.0
    t.set(True, 7.0)                 # a repeated True changes nothing
    t.set(False, 10.0)
    assert not t.paused
    assert t.time(11.0) == 7.0       # 4 s paused
    t.set(False, 12.0)
    t.set(True, 13.0)
    t.set(False, 14.0)
    assert t.time(15.0) == 10.0


def test_time_moving_back_never_goes_below():
    t = PauseTimer()
    t.set(True, 3.0)
    t.set(False, 2.0)                # a reset moved time back: no negative pause
    assert t.time(4.0) == 4.0
