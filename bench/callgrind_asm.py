#!/usr/bin/env python3
"""Instructions per record by machine instruction, from a callgrind profile.

    valgrind --tool=callgrind --dump-instr=yes --callgrind-out-file=cg.out \
        build/prof/orient euler2quat < 100k.csv > /dev/null
    python3 bench/callgrind_asm.py cg.out build/prof/orient 100000            # by function
    python3 bench/callgrind_asm.py cg.out build/prof/orient 100000 'CsvWriter::write('

By function it lists each function's own instructions a record, and how many of all of
them are saving and restoring registers (push, pop) or calls and returns: the cost of a
layer, as opposed to its work. With a pattern it prints the disassembly (objdump) of the
functions whose names contain it, each instruction with its count a record.
"""
import collections
import re
import subprocess
import sys


def costs_by_address(profile):
    """Self cost of each instruction address (callgrind's 'positions: instr line')."""
    costs = collections.Counter()
    last = 0
    call_line = False
    pos = re.compile(r'^(0x[0-9a-f]+|[+-]\d+|\*)\s+(?:[+-]?\d+|\*)\s+(\d+)')
    with open(profile) as f:
        for line in f:
            if line.startswith('calls='):
                call_line = True  # the next cost line is the call's inclusive cost
                continue
            m = pos.match(line)
            if not m:
                continue
            p, cost = m.group(1), int(m.group(2))
            last = int(p, 16) if p.startswith('0x') else last if p == '*' else last + int(p)
            if call_line:
                call_line = False
                continue
            costs[last] += cost
    return costs


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    profile, binary, records = sys.argv[1], sys.argv[2], int(sys.argv[3])
    pattern = sys.argv[4] if len(sys.argv) == 5 else None
    costs = costs_by_address(profile)
    listing = subprocess.run(['objdump', '-d', '--no-show-raw-insn', '-C', binary],
                             capture_output=True, text=True, check=True).stdout
    head = re.compile(r'^[0-9a-f]+ <(.*)>:')
    insn = re.compile(r'^\s+([0-9a-f]+):\s+(\S+)')
    function, shown = None, False
    own = collections.Counter()
    layer = collections.Counter()
    for line in listing.splitlines():
        m = head.match(line)
        if m:
            function = m.group(1)
            shown = pattern is not None and pattern in function
            if shown:
                print(line)
            continue
        m = insn.match(line)
        if not m:
            continue
        cost = costs.get(int(m.group(1), 16), 0) / records
        if shown and cost > 0:
            print(f'{cost:8.2f} {line}')
        if cost > 0:
            own[function] += cost
            op = m.group(2)
            layer['push/pop' if op in ('push', 'pop') else
                  'call/ret' if op.startswith(('call', 'ret')) else 'work'] += cost
    if pattern is None:
        for f, c in own.most_common(40):
            print(f'{c:8.1f}  {f[:150]}')
        print('a record:', ', '.join(f'{k} {v:.0f}' for k, v in layer.items()))


if __name__ == '__main__':
    main()
