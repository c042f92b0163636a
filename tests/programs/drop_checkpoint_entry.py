#!/usr/bin/python3
"""Remove one entry from the parameter text a checkpoint holds, as if the
build that wrote it had not had that entry (for checkpoint_resume.sh).

    drop_checkpoint_entry.py checkpoint.bin "Entry name"

The checkpoint is a Boost binary archive: the format tag and then the
parameter text, each a string stored as its 8-byte length and its bytes.
"""
import re
import struct
import sys

path, name = sys.argv[1], sys.argv[2]
data = bytearray(open(path, "rb").read())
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
open(path, "wb").write(data)
