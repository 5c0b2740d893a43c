# Use from another repository's .pre-commit-config.yaml:
#   - repo: <this repository>
#     rev: <tag>
#     hooks:
#       - id: foon-validate
#         args: [--strict]        # optional: any option of `foon validate`
- id: foon-validate
  name: validate FOON files
  description: Check FOON subgraph and universal files for syntax, structure, time and id problems.
  entry: python -m foon_tui.cli.hook
  language: python
  types: [text]
  # FOON files: *.foon and *.foon.json anywhere; *.txt named after FOON (FOON.txt) or inside
  # a folder whose name has 'foon' or 'subgraph' in it, except the tables kept beside them.
  # Override `files:` in your config if your subgraphs live elsewhere.
  files: |
    (?xi)
    (
      \.foon(\.json)?$
    | (^|/)[^/]*foon[^/]*\.txt$
    | (^|/)[^/]*(foon|subgraph)[^/]*/(.*/)?
      (?!(motions?|utensils|requirements[^/]*|constraints[^/]*|readme|license|licence|copying
         |changelog|changes|authors|notice|notes?|todo|cmakelists|robots)\.txt$)
      [^/]+\.txt$
    )
