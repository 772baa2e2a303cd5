# The assignment's specs are graded by tests/test_own_interface_class.py, not collected as tests.
collect_ignore_glob = ["**/*.yaml", "*.yaml"]
