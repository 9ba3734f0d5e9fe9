#!/usr/bin/env python3
"""A CSV file converted by orient on Spark, partition by partition.

    spark_pipe.py IN OUT [--partitions N] [--master URL] [--orient PATH] [--no-header]
                  [-- COMMAND [OPTIONS...]]        (default command: euler2quat)

OUT is a directory of part files (Spark's saveAsTextFile) which, concatenated in order
(cat OUT/part-*), are byte for byte what one `orient COMMAND < IN` writes, header
included. A bad record fails the job with orient's message (and its line, counted in
the partition), as a bad record stops one orient; give --keep-going after -- to skip bad
records instead, each partition then reporting its own.

Why each step (the README's recipe with RDD.pipe() loses rows silently):
  * The binary is shipped with addFile() and run by its path on the executor, so no
    PATH is needed there (pipe() clears the environment; orient, linked statically,
    needs none). Each partition runs one orient process on its lines.
  * Only the first partition holds the header line, so every partition is told it
    (--header, the file's first line): orient reads a chunk as it would read the file.
  * Only one partition writes the output header, the first that has records (a first
    partition of only the header line has none); the others run --headerless-output.
    A cheap first pass reads at most two lines of each partition to know which.
  * orient's exit status is checked, and its standard error is raised with it: pipe()'s
    checkCode=True reports only "exited with error code 3", the message stays in an
    executor's log, and without it a failing orient loses rows with the job "succeeding".
  * Lines are bytes end to end (use_unicode=False), so nothing is decoded and re-encoded.
Limits: Spark cuts the file into lines, so a quoted CSV field spanning lines must not be
cut (orient's own --threads keeps such records whole); line numbers in messages are the
partition's own.
"""
import argparse
import os
import stat
import subprocess
import sys
import threading
from itertools import islice


def orient_lines(exe, args, lines, partition):
    """Runs `exe args` on `lines` (bytes without line ends); yields its output lines."""
    proc = subprocess.Popen([exe] + args, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env={"LC_ALL": "C"})
    errors = []

    def feed():
        try:
            for line in lines:
                proc.stdin.write(line + b"\n")
        except BrokenPipeError:  # orient stopped at a bad record; its status says why
            pass
        finally:
            try:
                proc.stdin.close()
            except BrokenPipeError:
                pass

    def drain():
        errors.append(proc.stderr.read())

    threads = [threading.Thread(target=feed), threading.Thread(target=drain)]
    for t in threads:
        t.start()
    for line in proc.stdout:
        yield line[:-1] if line.endswith(b"\n") else line
    for t in threads:
        t.join()
    status = proc.wait()
    if status != 0:
        message = errors[0].decode("utf-8", "replace").strip()
        raise RuntimeError(f"orient {' '.join(args)} exited with status {status} on partition {partition}"
                           f" (lines counted in the partition): {message}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--partitions", type=int, default=None, help="at least this many partitions")
    parser.add_argument("--master", default="local[2]", help="Spark master URL (default local[2])")
    parser.add_argument("--orient", default=None,
                        help="the orient binary to ship (default: orient on PATH)")
    parser.add_argument("--no-header", action="store_true", help="IN has no header line")
    argv = sys.argv[1:]
    command = ["euler2quat"]
    if "--" in argv:
        at = argv.index("--")
        argv, command = argv[:at], argv[at + 1:]
    opts = parser.parse_args(argv)
    exe = opts.orient or next((os.path.join(d, "orient") for d in os.environ.get("PATH", "").split(os.pathsep)
                               if os.access(os.path.join(d, "orient"), os.X_OK)), None)
    if exe is None:
        sys.exit("spark_pipe.py: no orient on PATH; give --orient PATH")

    from pyspark import SparkFiles
    from pyspark.sql import SparkSession

    spark = SparkSession.builder.master(opts.master).appName("orient").getOrCreate()
    sc = spark.sparkContext
    sc.setLogLevel("ERROR")
    sc.addFile(os.path.abspath(exe))
    name = os.path.basename(exe)
    lines = sc.textFile(opts.input, opts.partitions, use_unicode=False)
    header = None if opts.no_header else os.fsdecode(lines.first())

    # Which partition writes the output header: the first with a record.
    def first_lines(index, it):
        yield index, sum(1 for _ in islice(it, 2))
    seen = dict(lines.mapPartitionsWithIndex(first_lines).collect())
    records = {i: n - (1 if i == 0 and header is not None else 0) for i, n in seen.items()}
    writer = next((i for i in sorted(records) if records[i] > 0), None)

    def run(index, it):
        if records.get(index, 0) <= 0:  # no records (or the header line alone)
            return
        exe_path = SparkFiles.get(name)
        mode = os.stat(exe_path).st_mode
        if not mode & stat.S_IXUSR:  # (addFile may not keep the mode)
            os.chmod(exe_path, mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
        args = list(command)
        if header is not None:
            args += ["--header", header]
            if index != writer:
                args.append("--headerless-output")
        yield from orient_lines(exe_path, args, it, index)

    lines.mapPartitionsWithIndex(run).saveAsTextFile(opts.output)
    spark.stop()


if __name__ == "__main__":
    main()
