# End-to-end tests: the real editor under Xvfb, driven with xdotool (scripts/dev test starts Xvfb).
