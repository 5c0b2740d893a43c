"""Issue 10's search example: a kitchen holding exactly a recipe's inputs, where FOON.txt's
earlier unit (from sliced bread) is what bfs picks first."""

from __future__ import annotations

from foon_tui.model import KitchenItem

# FOON.txt's earlier unit makes the plate with bread from *sliced* bread.
BASE = """\
//
O\tbread
S\tsliced
O\tplate
S\tempty
M\tplace
O\tplate
S\tcontains\t{bread}
//
"""
RECIPE = """\
# Source:\tsandwich.mp4
//
O1\tbread\t1
S1\twhole
O2\tplate\t0
S2\tempty
M1\tplace\t0:01\t0:03
O2\tplate\t0
S3\tcontains\t{bread}
//
O3\tcheese\t1
S4\tin\t[packet]
O2\tplate\t0
S3\tcontains\t{bread}
M1\tplace\t0:04\t0:06
O4\tsandwich\t0
S5\tcontains\t{bread,cheese}
//
"""
KITCHEN = [  # exactly the recipe's inputs
    {"label": "bread", "states": ["whole"], "ingredients": [], "container": None},
    {"label": "plate", "states": ["empty"], "ingredients": [], "container": None},
    {"label": "cheese", "states": [], "ingredients": [], "container": "packet"},
]
GOAL = KitchenItem(label="sandwich", ingredients=["bread", "cheese"])
