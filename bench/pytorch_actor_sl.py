#!/usr/bin/env python3
"""The paper's actor (paper Table I) trained by PyTorch the way vpf trains it in C++:
batch 32, +-10 % brightness, MAE loss, Adam 1e-4, an epoch over N in-memory images plus a
test pass over 32. The baseline of bench/trainer_sl_throughput.cc (same machine, same run,
same thread count), in NCHW and channels-last fp32, and channels-last under bf16 CPU autocast
(the loss in fp32, as vpf's --precision bf16). Prints one line per variant:
    pytorch <layout> <samples/s>
Needs Debian's python3-torch (scripts/setup.sh bench installs it)."""
import argparse
import time

import torch
from torch import nn


def actor() -> nn.Module:
    return nn.Sequential(
        nn.Conv2d(3, 32, 5), nn.ReLU(),
        nn.Conv2d(32, 128, 5), nn.ReLU(), nn.MaxPool2d(2),
        nn.Conv2d(128, 128, 5), nn.ReLU(), nn.MaxPool2d(2),
        nn.Conv2d(128, 32, 5), nn.ReLU(),
        nn.Flatten(), nn.Linear(2048, 256), nn.ReLU(), nn.Linear(256, 1024), nn.ReLU(),
        nn.Linear(1024, 2), nn.Tanh())


def epoch(net, opt, images, labels, memory_format, bf16=False):
    net.train()
    order = torch.randperm(images.shape[0])
    for start in range(0, images.shape[0], 32):
        idx = order[start:start + 32]
        x = images[idx].permute(0, 3, 1, 2).float().div(255)
        x = x * (1 + (torch.rand(x.shape[0], 1, 1, 1) * 0.2 - 0.1))  # +-10 % brightness
        x = x.contiguous(memory_format=memory_format)
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            out = net(x)
        loss = (out.float() - labels[idx]).abs().mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    net.eval()
    with torch.no_grad():  # the test pass vpf's epoch includes
        x = images[:32].permute(0, 3, 1, 2).float().div(255).contiguous(memory_format=memory_format)
        net(x)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--images", type=int, default=320)
    parser.add_argument("--epochs", type=int, default=2)
    parser.add_argument("--no-bf16", action="store_true", help="skip bf16 (a CPU that would emulate it)")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(1)
    images = torch.randint(0, 256, (args.images, 64, 64, 3), dtype=torch.uint8)
    labels = torch.rand(args.images, 2) * 2 - 1
    variants = (("NCHW", torch.contiguous_format, False), ("channels-last", torch.channels_last, False),
                ("channels-last-bf16", torch.channels_last, True))
    for name, fmt, bf16 in variants:
        if bf16 and args.no_bf16:
            continue
        net = actor().to(memory_format=fmt)
        opt = torch.optim.Adam(net.parameters(), lr=1e-4)
        epoch(net, opt, images, labels, fmt, bf16)  # warm-up
        start = time.perf_counter()
        for _ in range(args.epochs):
            epoch(net, opt, images, labels, fmt, bf16)
        seconds = time.perf_counter() - start
        print(f"pytorch {name} {args.epochs * args.images / seconds:.2f}", flush=True)


if __name__ == "__main__":
    main()
