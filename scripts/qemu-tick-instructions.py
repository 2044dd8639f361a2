#!/usr/bin/python3
"""Instructions executed inside one call of a function, from qemu-user's execution
trace: where callgrind cannot run the target's code (aarch64 on an x86-64 host),
`qemu-aarch64 -singlestep -d exec,nochain` logs one "Trace" line per executed
instruction. Counts from the first line at ENTRY to the return (the instruction
after the call site), for every call; prints the counts as a list.
usage: qemu-aarch64 -L SYSROOT -singlestep -d exec,nochain -D /dev/stdout PROG ARGS |
       scripts/qemu-tick-instructions.py ENTRY_ADDRESS_HEX
(docs/runtime.md, "The same paths on aarch64", has the whole recipe.)
"""
import sys


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    entry = int(sys.argv[1], 16)
    prev = None
    counting = False
    count = 0
    ret = None
    calls = []
    for line in sys.stdin:
        if not line.startswith("Trace"):
            continue
        # Trace 0: 0xHOST [FLAGS/GUEST_PC/...]
        pc = int(line.split("[", 1)[1].split("/")[1], 16)
        if counting:
            if pc == ret:
                calls.append(count)
                counting = False
            else:
                count += 1
        elif pc == entry and prev is not None:
            counting = True
            count = 1
            ret = prev + 4  # AArch64: the call (bl/blr) is one 4-byte instruction
        prev = pc
    print(calls)
    return 0 if calls else 1


if __name__ == "__main__":
    sys.exit(main())
