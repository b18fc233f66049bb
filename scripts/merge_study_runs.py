#!/usr/bin/python3
"""Merges the runs.csv of several `brash study` directories that varied the same key (for instance
one-seed studies run in parallel, or a setting added later) into DEST/runs.csv, renumbering the
settings by first appearance of the varied value. DEST/study.csv, if present, stays:
scripts/accuracy_tables.py takes from runs.csv every setting that study.csv lacks or has with fewer
seeds (so a study.csv of rows kept from earlier runs, as in docs/data/accuracy, is not lost).

    /usr/bin/python3 scripts/merge_study_runs.py DEST SRC [SRC ...]     # DEST may be one of the SRCs
"""
import csv
import os
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    dest, sources = sys.argv[1], sys.argv[2:]
    header, rows = None, []
    for src in sources:
        with open(os.path.join(src, "runs.csv"), newline="") as f:
            r = list(csv.reader(f))
        if header is None:
            header = r[0]
        elif r[0] != header:
            sys.exit("%s/runs.csv: columns differ from %s/runs.csv" % (src, sources[0]))
        rows += r[1:]
    key = header[1]  # the varied key (column 0 is the setting number)
    order = []
    for row in rows:
        if row[1] not in order:
            order.append(row[1])
    for row in rows:
        row[0] = str(order.index(row[1]))
    rows.sort(key=lambda row: (int(row[0]), int(row[2])))
    os.makedirs(dest, exist_ok=True)
    with open(os.path.join(dest, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    print("%s/runs.csv: %d runs of %s over %s" % (dest, len(rows), key, ", ".join(order)))


if __name__ == "__main__":
    main()
