#!/usr/bin/python3
"""Remove one entry from the parameter text a checkpoint holds, as if the
build that wrote it had not had that entry (for checkpoint_resume.sh).

    drop_checkpoint_entry.py checkpoint.bin "Entry name"

The file is a tag line, the CRC-32 of the payload (4 bytes, little-endian)
and the payload, a Boost binary archive: the format tag and then the
parameter text, each a string stored as its 8-byte length and its bytes.
The CRC is computed again for the changed payload.
"""
import re
import struct
import sys
import zlib

TAG = b"mbshell checkpoint, CRC-32:\n"
path, name = sys.argv[1], sys.argv[2]
content = open(path, "rb").read()
if not content.startswith(TAG):
    sys.exit("%s: no checksum tag" % path)
data = bytearray(content[len(TAG) + 4:])
tag = b"mbshell-dynamics checkpoint"
start = data.index(tag)
start += struct.unpack("<Q", data[start - 8:start])[0]
length = struct.unpack("<Q", data[start:start + 8])[0]
text = data[start + 8:start + 8 + length].decode()
kept, removed = re.subn(r"(?m)^ *set %s *=.*\n" % re.escape(name), "", text)
if removed != 1:
    sys.exit("%s: %d entries named %s" % (path, removed, name))
new = kept.encode()
data[start:start + 8 + length] = struct.pack("<Q", len(new)) + new
crc = struct.pack("<I", zlib.crc32(bytes(data)) & 0xFFFFFFFF)
open(path, "wb").write(TAG + crc + bytes(data))
