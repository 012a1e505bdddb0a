# Tests: gaigen
