"""The Examples sections of the reference run and print what they show (doctest), so that the
documentation cannot drift from the code.  Numbers are printed with the digits the docstrings
show; a docstring whose example no longer holds fails here.  Examples that start LAMMPS are
marked ``# doctest: +SKIP`` in their docstring (they take minutes and need the program); the
DSMC examples are short runs (about a second each)."""
import doctest

import pytest

import sonine
import sonine.md

DOCUMENTED = ["state", "closed_form", "converge", "table", "transport_ratio", "max_order",
              "spectrum", "dsmc", "dsmc_spectrum", "Estimate", "Units", "Units.values", "Units.spectrum", "Units.reduce",
              "Units.physical_from_params", "md.md", "md.mapping"]


@pytest.mark.parametrize("name", DOCUMENTED)
def test_docstring_example_runs_as_shown(name):
    fn = sonine
    for part in name.split("."):
        fn = getattr(fn, part)
    finder = doctest.DocTestFinder(recurse=False)
    tests = finder.find(fn, name, globs={})
    assert tests and tests[0].examples, "%s has no Examples section" % name
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    for t in tests:
        runner.run(t)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, "%d example(s) of sonine.%s fail" % (result.failed, name)
