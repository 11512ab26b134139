"""The kernel breakdown names what a variant does inside another kernel's row."""

import pathlib

import pandas as pd

from analysis import figures
from analysis.results import Results


def results_with(notes: dict) -> Results:
    catalogue = {"kernels": [{"name": k} for k in ("update1", "collision", "pressure", "sort")],
                 "variants": [{"name": "v", "kernels": notes}]}
    return Results(pathlib.Path("."), {}, catalogue, pd.DataFrame())


def test_a_note_naming_another_row_is_shown_as_folded():
    r = results_with({"update1": "in sort: the move is made in the sort's first pass",
                      "pressure": "in collision: its number density is summed by collision's walk",
                      "collision": "own"})
    assert figures.folded_kernels(r, "v") == ["update1 in sort", "pressure in collision"]
    assert figures.folded_kernels(r, "v@AVX2") == ["update1 in sort", "pressure in collision"]


def test_notes_without_a_row_name_fold_nothing():
    r = results_with({"update1": "plain per-particle loop", "pressure": "in nowhere: not a kernel"})
    assert figures.folded_kernels(r, "v") == []
