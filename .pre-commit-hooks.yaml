# Lets other repositories check their Reef specs with pre-commit (https://pre-commit.com).
# `language: system` runs the reefc on PATH: install Reef first (see README, "Specs in your
# own repository"). A repository whose specs are named otherwise sets its own `files:`.
- id: reefc-validate
  name: reefc validate
  description: Check Reef specs against the schema and the semantic rules, without compiling them.
  entry: reefc validate
  language: system
  files: \.reef\.(ya?ml|json)$
  types: [file]
