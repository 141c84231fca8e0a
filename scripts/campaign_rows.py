"""What the campaign-summary scripts share: reading a campaign's results.csv (or .csv.gz) as
rows, and writing a table to stdout and, if asked, to a file."""
import argparse
import csv
import gzip
import sys


def read_rows(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", newline="") as f:
        return list(csv.DictReader(f))


def emit(lines, out_path=None):
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if out_path:
        with open(out_path, "w") as f:
            f.write(text)


def arguments_and_rows(doc, name, many=False, extra=None):
    """The command line (RESULTS [--out FILE], or RESULTS... with many) and the rows of RESULTS;
    with many, each row gets "run" (the index of its file), so that job numbers of different
    campaigns stay apart. extra(parser) may add options. Exit 2 with one line naming the file
    when it cannot be read."""
    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results", nargs="+" if many else None)
    p.add_argument("--out", help="write the table here too (Markdown)")
    if extra:
        extra(p)
    a = p.parse_args()
    rows = []
    for run, path in enumerate(a.results if many else [a.results]):
        try:
            file_rows = read_rows(path)
        except (OSError, csv.Error, EOFError, UnicodeDecodeError) as e:
            print("%s: error: %s: %s" % (name, path, e), file=sys.stderr)
            sys.exit(2)
        for r in file_rows:
            r["run"] = run
        rows += file_rows
    return a, rows
