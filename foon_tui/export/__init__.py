"""Hand a FOON on: Graphviz pictures, GraphML and node-link JSON, PDDL.

``graph`` turns units into one plain graph (object and motion vertices, input and
output edges) that every format reads; ``dot`` writes Graphviz source, ``render``
runs the real ``dot`` program for svg/png/pdf, ``networks`` writes GraphML and
node-link JSON through networkx, and ``pddl`` writes a planning domain and problem.
Nothing here is imported until a command asks for a format.
"""

FORMATS = ("dot", "svg", "png", "pdf", "graphml", "json-graph", "pddl")
RENDERED = ("svg", "png", "pdf")
