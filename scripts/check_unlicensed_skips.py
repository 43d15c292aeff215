#!/usr/bin/env python3
"""Checks which tests skip for want of unlicensed data, against tests/unlicensed_tests.txt.

The project does not distribute data from sources without a licence (tests/data/README.md);
the tests that read such data skip where it is absent. tests/unlicensed_tests.txt lists them.

    check_unlicensed_skips.py listed --gtest BINARY [--list FILE]
        Runs the listed tests of the GoogleTest BINARY with EXOTENDON_SHARED_DATA set to an empty
        folder. Fails unless every listed test exists and is skipped with the message of
        EXOTENDON_REQUIRE_UNLICENSED naming a file of that folder (so every listed test really
        reads unlicensed data, and says which file it misses). ctest runs this as
        Data.UnlicensedTestsSkipWithoutTheData.

    check_unlicensed_skips.py report --junit CTEST.xml (--bare | --no-skips | --explain)
                              [--list FILE]
        Reads the JUnit report of a whole ctest run (ctest --output-junit CTEST.xml). Fails if a
        test failed or did not run. --no-skips (the set-up with the shared data beside the
        checkout): no test may be skipped. --bare (a copy of the repository alone): the skipped
        tests must be exactly the listed ones — a skip not on the list is a test that skips
        although it reads only project files; a listed test that ran reads no unlicensed data
        (the list is out of date) — and each must say why ("unlicensed data"). --explain (any
        set-up; scripts/quickstart.sh test): prints why each skipped test skipped; only listed
        tests may skip.

Exit status 0 when the check passes, 1 when it fails (one line per problem), 2 on bad usage.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

MESSAGE = "unlicensed data not distributed with the project"
DEFAULT_LIST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests",
                            "unlicensed_tests.txt")


def read_list(path):
    """The test names of the list: the first word of every line that is not blank or '#'."""
    names = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#"):
                names.append(line.split()[0])
    duplicates = sorted({n for n in names if names.count(n) > 1})
    return names, duplicates


def gtest_names(binary):
    out = subprocess.run([binary, "--gtest_list_tests"], check=True, capture_output=True,
                         text=True).stdout
    names, suite = set(), ""
    for line in out.splitlines():
        if not line.strip():
            continue
        if not line.startswith(" "):
            suite = line.split()[0]
        else:
            names.add(suite + line.split()[0])
    return names


def check_listed(args, listed, problems):
    known = gtest_names(args.gtest)
    for name in listed:
        if name not in known:
            problems.append(f"{name}: listed, but {os.path.basename(args.gtest)} has no such test")
    present = [n for n in listed if n in known]
    if not present:
        return
    with tempfile.TemporaryDirectory(prefix="exotendon-no-shared-data-") as tmp:
        empty = os.path.join(tmp, "shared-data")
        os.mkdir(empty)
        report = os.path.join(tmp, "report.xml")
        env = dict(os.environ, EXOTENDON_SHARED_DATA=empty)
        run = subprocess.run([args.gtest, "--gtest_filter=" + ":".join(present),
                              "--gtest_output=xml:" + report], env=env, capture_output=True,
                             text=True)
        if not os.path.isfile(report):
            problems.append(f"the test run wrote no report (exit {run.returncode}):\n"
                            f"{run.stdout[-3000:]}{run.stderr[-3000:]}")
            return
        results = {}
        for suite in ET.parse(report).getroot().iter("testsuite"):
            for case in suite.iter("testcase"):
                results[suite.get("name") + "." + case.get("name")] = case
        for name in present:
            case = results.get(name)
            if case is None:
                problems.append(f"{name}: did not run")
                continue
            failure = case.find("failure")
            skipped = case.find("skipped")
            if failure is not None:
                problems.append(f"{name}: failed without the unlicensed data (it must skip): "
                                f"{failure.get('message', '')[:500]}")
            elif skipped is None or case.get("result") != "skipped":
                problems.append(f"{name}: ran to the end without the unlicensed data: it reads "
                                "only project files and must not be on the list")
            else:
                message = skipped.get("message", "")
                if MESSAGE not in message or empty not in message:
                    problems.append(f"{name}: skipped, but not for a missing unlicensed file "
                                    f"of EXOTENDON_SHARED_DATA: {message[:500]}")
    print(f"check_unlicensed_skips: {len(present)} listed test(s) run without the unlicensed "
          "data")


def check_report(args, listed, problems):
    root = ET.parse(args.junit).getroot()
    skipped, ran = {}, 0
    for case in root.iter("testcase"):
        # gtest_discover_tests names a parametrised test "<gtest name>  # GetParam() = <value>"
        name = case.get("name").split("  # GetParam() = ")[0]
        status = case.get("status")
        out = case.findtext("system-out") or ""
        skip = case.find("skipped")
        if status == "run":
            ran += 1
        elif status == "notrun" and skip is not None and \
                skip.get("message", "").startswith("SKIP_"):
            skipped[name] = out
        elif status == "disabled":
            problems.append(f"{name}: disabled")
        else:
            problems.append(f"{name}: {status or 'no status'}"
                            + (f" ({skip.get('message')})" if skip is not None else ""))
    if args.no_skips:
        for name in sorted(skipped):
            problems.append(f"{name}: skipped, although the shared data should be present")
    elif args.explain:
        for name, out in sorted(skipped.items()):
            reason = next((line.strip() for line in out.splitlines() if MESSAGE in line),
                          "no reason given")
            print(f"skipped {name}: {reason}")
            if name not in listed:
                problems.append(f"{name}: skipped, but not on the list of unlicensed-data tests "
                                "(it must run from the repository alone)")
    else:
        for name in sorted(set(skipped) - set(listed)):
            problems.append(f"{name}: skipped, but not on the list of unlicensed-data tests "
                            "(it must run from the repository alone)")
        for name in listed:
            if name not in skipped:
                problems.append(f"{name}: on the list of unlicensed-data tests, but "
                                "not skipped without the data (out of date?)")
        for name, out in sorted(skipped.items()):
            if name in listed and MESSAGE not in out:
                problems.append(f"{name}: skipped without saying which unlicensed file it misses")
    print(f"check_unlicensed_skips: {ran} test(s) ran, {len(skipped)} skipped"
          + ("" if args.no_skips else f", {len(listed)} allowed to skip"
             + ("" if not skipped or not args.explain else
                " (unlicensed data the project does not distribute: tests/data/README.md)")))


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="mode", required=True)
    a = sub.add_parser("listed", help="run the listed tests without the unlicensed data")
    a.add_argument("--gtest", required=True, help="the GoogleTest binary")
    r = sub.add_parser("report", help="check a ctest JUnit report")
    r.add_argument("--junit", required=True, help="ctest --output-junit file")
    which = r.add_mutually_exclusive_group(required=True)
    which.add_argument("--bare", action="store_true", help="run without the shared data")
    which.add_argument("--no-skips", action="store_true", help="run with the shared data")
    which.add_argument("--explain", action="store_true",
                       help="any set-up: say why each test skipped; only listed ones may")
    for q in (a, r):
        q.add_argument("--list", default=DEFAULT_LIST, help="tests/unlicensed_tests.txt")
    args = p.parse_args(argv[1:])

    listed, duplicates = read_list(args.list)
    problems = [f"{n}: listed twice" for n in duplicates]
    if not listed:
        problems.append(f"{args.list}: no test listed")
    if args.mode == "listed":
        check_listed(args, listed, problems)
    else:
        check_report(args, listed, problems)
    for line in problems:
        print(line)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
