#!/usr/bin/env python3
"""Load on the live web view: N clients GET /api/scene as fast as they can for S seconds
while `werkbank serve --sim --loop` runs a simulated session in real time (issue 16:
at least 200 requests per second with 10 clients, the pipeline still real time).

  python3 scripts/web-load.py --werkbank build/app/werkbank            # starts its own server
  python3 scripts/web-load.py --url http://127.0.0.1:8080/             # or measures a running one
  python3 scripts/web-load.py --werkbank build/app/werkbank --rate 200 # at the target rate only

Prints the requests per second, the latency percentiles, and from /api/health before and
after: the packets the Workbench took per second (the simulated session delivers 35 per
second: 10 table images and 25 person-camera frames) and how many of them were pushed more
than 40 ms (one camera frame) after they were due. Exits 1 when a request failed.
"""
import argparse
import http.client
import json
import re
import subprocess
import sys
import threading
import time
import urllib.parse


def health(host, port):
    c = http.client.HTTPConnection(host, port, timeout=5)
    c.request("GET", "/api/health")
    return json.loads(c.getresponse().read())


def client(host, port, until, interval, results):
    c = http.client.HTTPConnection(host, port, timeout=5)
    latencies, failures, size = [], 0, 0
    due = time.time()
    while time.time() < until:
        if interval:
            due += interval
            time.sleep(max(0.0, due - time.time()))
        start = time.perf_counter()
        try:
            c.request("GET", "/api/scene")
            r = c.getresponse()
            body = r.read()
            if r.status != 200:
                failures += 1
            size = len(body)
        except (OSError, http.client.HTTPException):
            failures += 1
            c.close()
            c = http.client.HTTPConnection(host, port, timeout=5)
            continue
        latencies.append(time.perf_counter() - start)
    results.append((latencies, failures, size))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--werkbank", help="start `BIN serve --sim --loop` on a free port")
    parser.add_argument("--url", help="measure a running server instead")
    parser.add_argument("--clients", type=int, default=10)
    parser.add_argument("--seconds", type=float, default=10)
    parser.add_argument("--warm-up", type=float, default=2, help="seconds before measuring")
    parser.add_argument("--rate", type=float, default=0,
                        help="requests per second of all clients together (0: as fast as they can)")
    args = parser.parse_args()
    server = None
    if args.werkbank:
        server = subprocess.Popen([args.werkbank, "serve", "--sim", "--loop", "--port", "0"],
                                  stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        line = server.stdout.readline()
        m = re.search(r"(http://[\d.]+:\d+/)", line)
        if not m:
            server.kill()
            sys.exit("werkbank serve did not print its address: " + line)
        url = m.group(1)
    elif args.url:
        url = args.url
    else:
        sys.exit("give --werkbank BIN or --url URL")
    parsed = urllib.parse.urlparse(url)
    host, port = parsed.hostname, parsed.port
    try:
        time.sleep(args.warm_up)
        before, t0 = health(host, port), time.time()
        results, threads = [], []
        until = time.time() + args.seconds
        for _ in range(args.clients):
            interval = args.clients / args.rate if args.rate > 0 else 0
            threads.append(threading.Thread(target=client,
                                            args=(host, port, until, interval, results)))
            threads[-1].start()
        for t in threads:
            t.join()
        after, t1 = health(host, port), time.time()
    finally:
        if server:
            server.terminate()
            server.wait(timeout=10)
    latencies = sorted(l for r in results for l in r[0])
    failures = sum(r[1] for r in results)
    wall = t1 - t0
    requests = len(latencies)
    pct = lambda p: latencies[min(len(latencies) - 1, int(p * len(latencies)))] * 1000
    print("clients %d, %.1f s: %d GET /api/scene, %.0f per second, %d failed" %
          (args.clients, args.seconds, requests, requests / args.seconds, failures))
    if latencies:
        print("latency ms: median %.2f, p90 %.2f, p99 %.2f, max %.2f (scene %d bytes)" %
              (pct(0.5), pct(0.9), pct(0.99), latencies[-1] * 1000, results[0][2]))
    print("pipeline: %.1f packets per second taken (the session delivers 35), %d of %d pushed "
          "more than 40 ms late, lag of the last %.1f ms" %
          ((after["packets"] - before["packets"]) / wall,
           after["late_packets"] - before["late_packets"], after["packets"] - before["packets"],
           after["lag_ms"]))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
