# End-to-end tests of legacy_sph: book runs, golden files, pair-set agreement, bad input.
