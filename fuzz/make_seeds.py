#!/usr/bin/env python3
"""Writes the handwritten binary seeds of fuzz/corpus/ (the text ones are
plain files; the cut recordings are described in docs/fuzzing.md).
Run from the repository root: python3 fuzz/make_seeds.py"""
import gzip
import os
import struct

CORPUS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def write(target, name, data):
    os.makedirs(os.path.join(CORPUS, target), exist_ok=True)
    with open(os.path.join(CORPUS, target, name), "wb") as f:
        f.write(data)


# AEDAT 3.1 (libcaer): a 28-byte packet header (type, source, event size,
# timestamp offset, timestamp overflow, capacity, number, valid), then events;
# polarity events are (x << 17 | y << 2 | p << 1 | valid, t).
def aedat31_packet(kind, size, overflow, events, number=None):
    n = len(events) // size if number is None else number
    return struct.pack("<hhiiiiii", kind, 1, size, 4, overflow, n, n, n) + events


def polarity(x, y, p, t, valid=1):
    return struct.pack("<Ii", (x << 17) | (y << 2) | (p << 1) | valid, t)


HEADER31 = b"#!AER-DAT3.1\r\n#Format: RAW\r\n#Source 1: DAVIS346B\r\n#!END-HEADER\r\n"
events = polarity(1, 2, 1, 100) + polarity(3, 4, 0, 110, valid=0) + polarity(345, 259, 0, 120)
write("fuzz_reader_aedat3", "polarity.aedat",
      HEADER31 + aedat31_packet(1, 8, 0, events) + aedat31_packet(3, 36, 0, bytes(72))
      + aedat31_packet(0, 8, 0, bytes(8)) + aedat31_packet(1, 8, 1, polarity(7, 8, 1, 5)))
write("fuzz_reader_aedat3", "frame_then_polarity.aedat",
      HEADER31 + aedat31_packet(2, 100, 0, bytes(100)) + aedat31_packet(1, 8, 0, polarity(9, 9, 1, 7)))
write("fuzz_reader_aedat3", "short_packet.aedat", HEADER31 + aedat31_packet(1, 8, 0, events, number=1000))

# EVT 2.0 words (32 bit): type in bits 31:28; TIME_HIGH (0x8) carries t[33:6],
# CD_OFF/CD_ON (0x0/0x1) carry t[5:0] << 22 | x << 11 | y.
evt2_header = b"% evt 2.0\n% format EVT2;height=260;width=346\n% end\n"
def evt2_cd(on, t_low, x, y):
    return struct.pack("<I", (on << 28) | (t_low << 22) | (x << 11) | y)
write("fuzz_reader_evt2", "no_time_high.raw", evt2_header + evt2_cd(1, 3, 10, 20) + evt2_cd(0, 4, 11, 21))
write("fuzz_reader_evt2", "time_high.raw",
      evt2_header + struct.pack("<I", (0x8 << 28) | 5) + evt2_cd(1, 3, 10, 20) + evt2_cd(0, 63, 345, 259))

# AEDAT 2.0 cut in the middle of an event (8 bytes: address, timestamp, big endian).
aedat2 = b"#!AER-DAT2.0\r\n# AEChip: eu.seebetter.ini.chips.davis.DAVIS346B\r\n"
write("fuzz_reader_aedat2", "cut_mid_event.aedat", aedat2 + struct.pack(">II", 0x00000000, 10) + b"\x00\x01\x02")

# The gzip form of the golden CSV layout.
write("fuzz_reader_csv", "gzip.csv.gz", gzip.compress(b"i,t_us,x,y,p\n0,1,2,3,1\n1,5,6,7,0\n", mtime=0))
