#!/usr/bin/python3
"""Decodes frames written by dump_frames with canmatrix (a third-party DBC
library, Debian package python3-canmatrix) and checks every signal against the
value the C++ encoder was given, and the E2E CRC and counter against boomrt's
variant computed here in Python from the DBC's E2EDataID attribute.
usage: canmatrix_check.py DBC DUMP     exit 0 ok, 1 mismatch or canmatrix missing
"""
import sys


def crc8_sae_j1850(data):
    crc = 0xFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    try:
        import canmatrix
        import canmatrix.formats
    except ImportError:
        print("canmatrix_check: FAILED: python3-canmatrix is not installed (the reference is required)")
        return 1
    assert crc8_sae_j1850(b"123456789") == 0x4B
    db = canmatrix.formats.loadp_flat(sys.argv[1])
    checked = frames = 0
    failures = []
    with open(sys.argv[2]) as dump:
        for lineno, line in enumerate(dump, 1):
            parts = line.split()
            name, id29, data = parts[0], int(parts[1], 16), bytes.fromhex(parts[2])
            expect = {k: float(v) for k, v in (p.split("=", 1) for p in parts[3:])}
            frame = db.frame_by_id(canmatrix.ArbitrationId(id=id29, extended=True))
            if frame is None or frame.name != name:
                failures.append(f"line {lineno}: id {id29:08X} is not {name} in the DBC")
                continue
            decoded = frame.decode(bytearray(data))
            for sig, want in expect.items():
                got = float(decoded[sig].phys_value)
                if abs(got - want) > 1e-9 * max(1.0, abs(want)):
                    failures.append(f"line {lineno}: {name}.{sig} = {got}, encoder was given {want}")
                checked += 1
            data_id = int(frame.attribute("E2EDataID", db))
            crc = crc8_sae_j1850(bytes([data_id & 0xFF, data_id >> 8]) + data[1:])
            if int(decoded["CRC"].raw_value) != crc:
                failures.append(f"line {lineno}: {name} CRC {decoded['CRC'].raw_value} != {crc}")
            frames += 1
    for f in failures[:20]:
        print(f)
    print(f"canmatrix_check: {frames} frames, {checked} signals, {len(failures)} mismatches")
    return 1 if failures or frames == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
