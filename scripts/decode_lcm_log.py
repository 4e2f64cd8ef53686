#!/usr/bin/env python3
"""Decodes an lcm-logger log with swimbench's generated Python LCM types.

    scripts/decode_lcm_log.py --types build/release/lcmtypes/python session.lcm [--channel PLANT_TRUTH]

Prints one JSON object per event: {"channel", "timestamp", "type", "fields", "names"} (large byte
arrays, such as camera images, are summarised by their length). A field that holds one of a closed
set of values has constants named after it (client_state: CLIENT_STATE_STREAMING, ...); "names"
gives each such field's value by its constant's name with the prefix dropped ("STREAMING"), or
"unknown (N)" for a value no constant names. The log format is LCM's event log:
big-endian sync word 0xEDA1DA01, event number (int64), timestamp in microseconds (int64),
channel length (int32), data length (int32), channel, data. Messages whose fingerprint matches
no known type are reported as unknown, not guessed.
"""
import argparse
import importlib
import json
import pkgutil
import struct
import sys

SYNC = 0xEDA1DA01


def load_types(path):
    sys.path.insert(0, path)
    package = importlib.import_module("swimbench_lcm")
    types = {}
    for info in pkgutil.iter_modules(package.__path__):
        module = importlib.import_module("swimbench_lcm." + info.name)
        cls = getattr(module, info.name)
        types[cls._get_packed_fingerprint()] = cls
    return types


def events(f):
    header = struct.Struct(">IqqII")
    while True:
        raw = f.read(header.size)
        if not raw:
            return
        if len(raw) < header.size:
            raise ValueError("truncated event header at the end of the log")
        sync, number, utime, channel_len, data_len = header.unpack(raw)
        if sync != SYNC:
            raise ValueError("bad sync word 0x%08X at event after #%d" % (sync, number))
        channel = f.read(channel_len).decode()
        data = f.read(data_len)
        if len(data) < data_len:
            raise ValueError("truncated event data on channel " + channel)
        yield number, utime, channel, data


def fields(msg):
    out = {}
    for name in msg.__slots__:
        value = getattr(msg, name)
        if isinstance(value, (bytes, bytearray)):
            value = {"bytes": len(value)}
        elif isinstance(value, list) and len(value) > 64:
            value = {"values": len(value)}
        out[name] = value
    return out


def names(msg):
    out = {}
    constants = [c for c in dir(type(msg)) if c.isupper()]
    for name in msg.__slots__:
        value = getattr(msg, name)
        prefix = name.upper() + "_"
        mine = [c for c in constants if c.startswith(prefix)]
        if isinstance(value, bool) or not isinstance(value, int) or not mine:
            continue
        known = [c[len(prefix):] for c in mine if getattr(type(msg), c) == value]
        out[name] = known[0] if known else "unknown (%d)" % value
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--types", required=True, help="folder holding the generated swimbench_lcm package")
    ap.add_argument("--channel", help="only this channel")
    ap.add_argument("log")
    args = ap.parse_args()
    types = load_types(args.types)
    with open(args.log, "rb") as f:
        for number, utime, channel, data in events(f):
            if args.channel and channel != args.channel:
                continue
            cls = types.get(data[:8])
            if cls is None:
                print(json.dumps({"channel": channel, "timestamp": utime, "type": "unknown"}))
                continue
            msg = cls.decode(data)
            print(json.dumps({"channel": channel, "timestamp": utime, "type": cls.__name__, "fields": fields(msg),
                              "names": names(msg)}))


if __name__ == "__main__":
    main()
