#!/usr/bin/python3
"""A userspace Ethernet hub with netem-like links, for the namespace testbed (tests/netns/testbed.sh).

Some kernels (the CI VM's among them) have no sch_netem, so delay and loss cannot come from `tc`.
This process owns one TAP device per host; it creates them in its own (switch) namespace, moves each
into its host's namespace, and forwards every frame read from one TAP to every other TAP (a hub: hosts
drop frames not addressed to them). A frame from port i to port j is delayed by the one-way delay of
port i's link plus that of port j's (each sampled uniformly in delay +- jitter, like netem on both
ends of a veth) and dropped with port i's and port j's loss probabilities. Frames between two ports
never overtake each other (TCP copes with reordering, but FIFO keeps the link easy to reason about).

A link is cut by setting the TAP down inside its host namespace (`ip link set dev X down`): the
kernel then stops sending on it and frames written to it are discarded.

  linkemu.py --ready FILE --seed N PORT...     PORT = TAPNAME:NETNS:DELAY_MS:JITTER_MS:LOSS
"""
import argparse
import fcntl
import heapq
import os
import random
import select
import signal
import struct
import subprocess
import sys
import time

TUNSETIFF = 0x400454CA
IFF_TAP = 0x0002
IFF_NO_PI = 0x1000


def open_tap(name):
    fd = os.open("/dev/net/tun", os.O_RDWR | os.O_NONBLOCK)
    fcntl.ioctl(fd, TUNSETIFF, struct.pack("16sH", name.encode(), IFF_TAP | IFF_NO_PI))
    return fd


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ready", required=True, help="written once every TAP is in its namespace")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("ports", nargs="+")
    args = parser.parse_args()
    rng = random.Random(args.seed)
    ports = []
    for spec in args.ports:
        name, netns, delay, jitter, loss = spec.split(":")
        fd = open_tap(name)
        # The fd stays attached to the device after it moves to the host's namespace.
        subprocess.run(["ip", "link", "set", "dev", name, "netns", netns], check=True)
        ports.append({"fd": fd, "delay": float(delay) / 1000, "jitter": float(jitter) / 1000, "loss": float(loss)})
    with open(args.ready + ".tmp", "w") as f:
        f.write("%d\n" % os.getpid())
    os.rename(args.ready + ".tmp", args.ready)

    running = [True]
    signal.signal(signal.SIGTERM, lambda *_: running.__setitem__(0, False))
    signal.signal(signal.SIGINT, lambda *_: running.__setitem__(0, False))
    fds = {p["fd"]: i for i, p in enumerate(ports)}
    pending = []  # (due, sequence, out fd, frame)
    last_due = {}  # (in, out) -> due of the previous frame: no overtaking
    sequence = 0

    def sample(p):
        return max(0.0, p["delay"] + rng.uniform(-p["jitter"], p["jitter"])) if p["delay"] > 0 else 0.0

    while running[0]:
        timeout = max(0.0, pending[0][0] - time.monotonic()) if pending else 0.5
        try:
            readable, _, _ = select.select(list(fds), [], [], timeout)
        except InterruptedError:
            continue
        now = time.monotonic()
        for fd in readable:
            i = fds[fd]
            for _ in range(64):
                try:
                    frame = os.read(fd, 65536)
                except (BlockingIOError, OSError):
                    break
                for j, out in enumerate(ports):
                    if j == i:
                        continue
                    if rng.random() < ports[i]["loss"] or rng.random() < out["loss"]:
                        continue
                    due = max(now + sample(ports[i]) + sample(out), last_due.get((i, j), 0.0))
                    last_due[(i, j)] = due
                    sequence += 1
                    heapq.heappush(pending, (due, sequence, out["fd"], frame))
        now = time.monotonic()
        while pending and pending[0][0] <= now:
            _, _, fd, frame = heapq.heappop(pending)
            try:
                os.write(fd, frame)
            except OSError:
                pass  # the link is down (or its queue full): the frame is lost, as on a wire
    return 0


if __name__ == "__main__":
    sys.exit(main())
