# Tests: assets
