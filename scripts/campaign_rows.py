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


def arguments_and_rows(doc, name):
    """The command line (RESULTS [--out FILE]) and the rows of RESULTS; exit 2 with one line
    naming the file when it cannot be read."""
    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results")
    p.add_argument("--out", help="write the table here too (Markdown)")
    a = p.parse_args()
    try:
        return a, read_rows(a.results)
    except (OSError, csv.Error, EOFError, UnicodeDecodeError) as e:
        print("%s: error: %s: %s" % (name, a.results, e), file=sys.stderr)
        sys.exit(2)
