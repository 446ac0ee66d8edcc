"""The run parameters a sweep may set, and how each becomes a skog-sim
option. One table, so that the parser, the plan and the command line
agree on every key."""

FILE, NUMBER, FLAG = "file", "number", "flag"


class Key:
    def __init__(self, name, kind, option, minimum=None, help=""):
        self.name = name
        self.kind = kind
        self.option = option  # skog-sim's option; None: handled specially
        self.minimum = minimum
        self.help = help


KEYS = [
    Key("machine", FILE, "--machine", help="machine file (docs/formats/machine.md)"),
    Key("track", FILE, "--track", help="track grid (geo2grid, skog-track)"),
    Key("tyre", FILE, None, help="tyre file put on every wheel (default: the machine's)"),
    Key("soil", FILE, "--soil", help="soil file (skog-sim --soil), when given"),
    Key("speed", NUMBER, "--speed", 0, "m/s"),
    Key("distance", NUMBER, "--distance", 0, "m"),
    Key("time", NUMBER, "--time", 0, "s"),
    Key("dt", NUMBER, "--dt", 0, "s"),
    Key("payload", NUMBER, "--payload", 0, "kg"),
    Key("settle", NUMBER, "--settle", 0, "s"),
    Key("csv_interval", NUMBER, "--csv-interval", 0, "s"),
    Key("follow_line", FLAG, "--follow-line", help="yes or no"),
]
BY_NAME = {k.name: k for k in KEYS}
REQUIRED = ("machine", "track")
