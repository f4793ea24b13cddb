#!/usr/bin/python3
"""Makes a large benchmark dump by repeating a LIGGGHTS/LAMMPS dump (plain or .gz) N times.

    scripts/repeat_dump.py datasets/liggghts/cs_clump_R2/dump.cs_clump.txt.gz 10 /tmp/dump.cs_x10.txt

The copies' timesteps are shifted so that they form one increasing sequence: copy k adds
k * (last - first + interval) to every timestep (interval: the spacing of the first two
frames). Plain concatenation would repeat the timesteps, and `rodflow import liggghts` keeps the
later frames of a timestep that goes back, so ten plain copies would import as one. The output
is plain text (the numpy baseline reads plain text only). Nothing else is changed.
"""
import gzip
import sys


def read_text(path):
    with open(path, 'rb') as f:
        magic = f.read(2)
    opener = gzip.open if magic == b'\x1f\x8b' else open
    with opener(path, 'rb') as f:
        return f.read()


def timesteps(lines):
    return [int(lines[i + 1]) for i, line in enumerate(lines) if line.strip() == b'ITEM: TIMESTEP']


def main(argv):
    if len(argv) != 4:
        sys.stderr.write(__doc__)
        return 2
    source, copies, output = argv[1], int(argv[2]), argv[3]
    lines = read_text(source).split(b'\n')
    steps = timesteps(lines)
    if len(steps) < 2:
        sys.stderr.write(f"{source}: needs at least 2 frames to know the timestep interval\n")
        return 1
    period = steps[-1] - steps[0] + (steps[1] - steps[0])
    step_lines = [i + 1 for i, line in enumerate(lines) if line.strip() == b'ITEM: TIMESTEP']
    with open(output, 'wb') as out:
        for k in range(copies):
            for i, step in zip(step_lines, steps):
                lines[i] = str(step + k * period).encode()
            out.write(b'\n'.join(lines))
            if lines[-1] != b'':
                out.write(b'\n')
    print(f"{output}: {copies} copies of {len(steps)} frames, timesteps {steps[0]}..{steps[-1] + (copies - 1) * period}")
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
