#!/usr/bin/env python3
"""Checks a run's summary.json against conditions, each 'key.path OP value' with OP one of
< <= > >= == (value a number or a word). Prints every value it checked; exits 1 on the first
condition that fails. Usage: check_summary.py RUN_DIR 'status == completed' 'metrics.x < 0.1'"""
import json
import operator
import os
import sys

OPS = {"<=": operator.le, ">=": operator.ge, "==": operator.eq, "<": operator.lt, ">": operator.gt}


def lookup(summary, path):
    value = summary
    for part in path.split("."):
        value = value[part]
    return value


def main(run_dir, conditions):
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    failed = False
    for condition in conditions:
        path, op, expected = condition.split(maxsplit=2)
        value = lookup(summary, path)
        try:
            expected_value = float(expected)
        except ValueError:
            expected_value = expected
        ok = value is not None and OPS[op](value, expected_value)
        print(f"{'ok  ' if ok else 'FAIL'} {path} = {value} ({op} {expected})")
        failed = failed or not ok
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
