"""The names of the retrieval algorithms and objectives: the one list of each.

Nothing is imported here, so the CLI builds its parser (``--algorithm``, ``--objective``
choices) without loading the search itself.
"""

GREEDY = ("bfs", "gbfs-success", "gbfs-inputs")
PAPER = ("bfs", "ids", "gbfs-success", "gbfs-inputs")  # the paper's four (Tables 2 and 3)
ALGORITHMS = (*PAPER, "optimal")  # optimal: see foon_tui.search.optimal
OBJECTIVES = ("units", "success", "lex")  # what an optimal tree is best at
