#!/usr/bin/python3
"""Write a variant of a deal.II parameter file.

    prm_variant.py base.prm out.prm "Section/Entry=value" ...

Each override replaces the entry in its (top-level) subsection, or adds it
there (or adds the subsection) if the base file does not set it. Comments
and the order of the base file are kept.
"""
import sys


def variant(lines, overrides):
    pending = dict(overrides)
    out = []
    section = None
    for line in lines:
        stripped = line.strip()
        if stripped.startswith("subsection "):
            section = stripped[len("subsection "):].strip()
        elif stripped == "end" and section is not None:
            for key in [k for k in pending if k[0] == section]:
                out.append("  set %s = %s\n" % (key[1], pending.pop(key)))
            section = None
        elif stripped.startswith("set ") and section is not None:
            name = stripped[4:].split("=", 1)[0].strip()
            if (section, name) in pending:
                line = "  set %s = %s\n" % (name, pending.pop((section, name)))
        out.append(line)
    sections = {}
    for (sec, name), value in pending.items():
        sections.setdefault(sec, []).append((name, value))
    for sec, entries in sections.items():
        out.append("subsection %s\n" % sec)
        out.extend("  set %s = %s\n" % e for e in entries)
        out.append("end\n")
    return out


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    overrides = {}
    for arg in sys.argv[3:]:
        path, value = arg.split("=", 1)
        section, entry = path.split("/", 1)
        overrides[(section.strip(), entry.strip())] = value.strip()
    with open(sys.argv[1]) as f:
        lines = f.readlines()
    with open(sys.argv[2], "w") as f:
        f.writelines(variant(lines, overrides))


if __name__ == "__main__":
    main()
