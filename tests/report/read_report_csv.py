# Reads every CSV table of a rodflow report directory the way a script would (the csv module and
# float()), for tests/report/test_report.cpp and tests/campaign/test_campaign.cpp:
#   - every NAME.csv has its units sidecar NAME.units.csv (docs/report.md "CSV files") listing the
#     same columns in the same order, each with a kind (text or number), a unit and a description;
#   - every cell of a number column is empty (a missing value) or reads with float() as a finite
#     number; a "number" column that is empty in every row still counts (e.g. no errors);
#   - text columns are only the named ones below (names and words, never values);
#   - no cell is a placeholder ("–", "nan", "n/a") instead of an empty one, and no cell outside the
#     sentence columns (a claim, what was measured in words, a rule, a note) packs a value and its
#     error into one string ("0.638 ± 0.013": claim_values.csv has those numbers one by one).
# Prints one JSON line: the files, columns and numbers read; exits 1 with the reason on the first
# violation. Usage: python3 read_report_csv.py REPORT_DIR
import csv
import json
import math
import os
import sys

SENTENCE_COLUMNS = {"claim", "measured", "rule", "note"}
TEXT_COLUMNS = {
    "case", "group", "scene", "kind", "engine", "source", "definition", "derivative", "relation", "note", "claim",
    "measured", "rule", "verdict", "alpha", "parameter", "role", "file", "sha256", "quantity", "unit",
    "k_source", "subject", "series", "ci_method", "strain_kinematic_source", "strain_orientation_source",
}


def fail(message):
    print(message, file=sys.stderr)
    sys.exit(1)


def rows_of(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


def main(directory):
    tables = sorted(n for n in os.listdir(directory) if n.endswith(".csv") and not n.endswith(".units.csv"))
    if not tables:
        fail(directory + ": no CSV file")
    summary = {"files": [], "numeric_columns": 0, "text_columns": 0, "numbers": 0, "empty": 0, "columns": {}}
    for name in tables:
        path = os.path.join(directory, name)
        sidecar = os.path.join(directory, name[: -len(".csv")] + ".units.csv")
        if not os.path.exists(sidecar):
            fail(path + ": no units sidecar " + os.path.basename(sidecar))
        units = rows_of(sidecar)
        if units[0] != ["column", "kind", "unit", "description"]:
            fail(sidecar + ": header is " + repr(units[0]))
        rows = rows_of(path)
        header = rows[0]
        declared = [u[0] for u in units[1:]]
        if declared != header:
            fail(sidecar + ": lists " + repr(declared) + ", " + name + " has " + repr(header))
        kinds = {u[0]: u[1] for u in units[1:]}
        for r, row in enumerate(rows[1:], start=2):
            if len(row) != len(header):
                fail("%s:%d: %d cells, header has %d" % (path, r, len(row), len(header)))
            for c, cell in enumerate(row):
                if cell.strip() in ("–", "nan", "NaN", "n/a") or ("±" in cell and header[c] not in SENTENCE_COLUMNS):
                    fail("%s:%d: column %s holds %r" % (path, r, header[c], cell))
                if kinds[header[c]] == "text":
                    continue
                if cell == "":
                    summary["empty"] += 1
                    continue
                try:
                    value = float(cell)
                except ValueError:
                    fail("%s:%d: column %s (number) holds %r" % (path, r, header[c], cell))
                if not math.isfinite(value):
                    fail("%s:%d: column %s holds %r" % (path, r, header[c], cell))
                summary["numbers"] += 1
        for column in header:
            kind = kinds[column]
            if kind not in ("text", "number"):
                fail(sidecar + ": column " + column + " has kind " + repr(kind))
            if kind == "text" and column not in TEXT_COLUMNS:
                fail(sidecar + ": column " + column + " is declared text (a value column must be a number)")
            summary["text_columns" if kind == "text" else "numeric_columns"] += 1
        summary["files"].append(name)
        summary["columns"][name] = header
    print(json.dumps(summary))


if __name__ == "__main__":
    main(sys.argv[1])
