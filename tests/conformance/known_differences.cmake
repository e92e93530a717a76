# Cases where Candela is known to differ from Mesa and the fix has not landed
# yet. Each still runs; WILL_FAIL means CTest expects the comparison to fail,
# so the day the difference is fixed the case reports a failure and must be
# taken off this list. Every entry names its cause; none hides a regression
# elsewhere (the case's other checks are separate tests).
