#!/usr/bin/env python3
"""Seals a hand-edited saved state or native checkpoint again, as anyone can
(the checksum has no key: emulator/files/sealed_file.hpp): drops a last
"checksum" line if there is one and appends the FNV-1a 64 of the bytes
before it. How the catalogue's re-sealed cases were made:
    python3 tests/bad-input/seal.py FILE"""
import sys

path = sys.argv[1]
data = open(path, 'rb').read()
lines = data.split(b'\n')
if len(lines) >= 2 and lines[-1] == b'' and lines[-2].startswith(b'checksum '):
    data = b'\n'.join(lines[:-2]) + b'\n'
h = 0xcbf29ce484222325
for b in data:
    h = ((h ^ b) * 0x100000001b3) & 0xffffffffffffffff
open(path, 'wb').write(data + b'checksum %016x\n' % h)
