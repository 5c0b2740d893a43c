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
  # Every file with a FOON suffix, wherever it lives (foon_tui.paths.hook_files_pattern();
  # a test keeps the two equal). The hook itself skips side tables (motion.txt,
  # utensils.txt, ...) by name and other text by content: a .txt file is FOON when it
  # has '//' separators and O or M lines.
  files: (?i)(\.foon\.json|\.foon|\.txt)$
