"""Reads skog-sim's summary (docs/skog-sim.md, Output): `key value` lines,
tables with a header line (per wheel, per angle), and the timing after
'# timing'. Only the figures the table wants are taken; numbers are kept
as skog-sim printed them, so that equal runs give equal tables."""
import re

NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
# settings skog-sim echoes (they are the run's parameters) and timing
# detail: not figures of the table
ECHOES = {"payload_kg", "speed_mps", "dt_s", "statistics_from_s"}
TIMING_KEPT = ("real_time_factor", "wall_s")
WHEEL_KNOWN = ("peak_fx_N", "mean_fx_N", "peak_fy_N", "mean_m2", "mean_slip")


def is_number(t):
    try:
        float(t)
        return True
    except ValueError:
        return False


def parse(text):
    """Returns (figures, timing): two lists of (name, text), in order."""
    figures, timing = [], []
    header = None
    in_timing = False
    for line in text.split("\n"):
        toks = line.split()
        if not toks:
            header = None
            continue
        if line.startswith("#"):
            in_timing = in_timing or "timing" in line
            header = None
            continue
        if header is not None and len(toks) == len(header) and all(is_number(t) for t in toks[1:]):
            row = toks[0]
            for col, val in zip(header[1:], toks[1:]):
                if header[0] == "wheel" and col in WHEEL_KNOWN:
                    continue
                if header[0] == "angle" and col != "range_deg":
                    continue
                figures.append((f"{row}_{col}", val))
            continue
        header = None
        if toks[0] == "stopped_by" and not in_timing:
            figures.append(("stopped_by", " ".join(toks[1:])))
            continue
        if len(toks) >= 2 and NAME.match(toks[0]) and not any(is_number(t) for t in toks):
            header = toks  # a table's header: names only
            continue
        if len(toks) > 2 and NAME.match(toks[0]) and is_number(toks[1]) and toks[2].startswith("("):
            toks = toks[:2]  # 'key number (what it is)': the number
        if len(toks) == 2 and NAME.match(toks[0]):
            key, val = toks
            if in_timing:
                if key in TIMING_KEPT:
                    timing.append((key, val))
            elif is_number(val) and key not in ECHOES:
                figures.append((key, val))
    return figures, timing
