"""Every object of the Python reference (docs/python/index.rst) has a numpydoc docstring:
Parameters naming exactly the parameters of its signature, Returns, and Examples with doctest
lines, and every formula in a math role (so that it is rendered).  The documentation site
checks the same with numpydoc (docs/conf.py, numpydoc_validation_checks), which is not
installed where this suite runs; this is an independent reading of the same sections, by the
same rule for the exceptions (documented by their class docstring)."""
import inspect
import os
import re

import pytest

import sonine
import sonine.md

from conftest import SOURCE_DIR

INDEX = os.path.join(SOURCE_DIR, "docs", "python", "index.rst")
# an installed package's tests have no source tree, hence no reference to read
needs_index = pytest.mark.skipif(not os.path.exists(INDEX),
                                 reason="no docs/python/index.rst under %s" % SOURCE_DIR)


def reference_names():
    """The objects the reference documents: the autosummary entries of the index, qualified
    by the module of the currentmodule/automodule directive above them."""
    if not os.path.exists(INDEX):
        return []
    with open(INDEX, encoding="utf-8") as f:
        text = f.read()
    module, out = "sonine", []
    for line in text.splitlines():
        m = re.match(r"\.\. (?:currentmodule|automodule):: (\S+)", line)
        if m:
            module = m.group(1)
        elif re.match(r"^\s{3}(\w+)\s*$", line):
            out.append("%s.%s" % (module, line.strip()))
    return out


def resolve(name):
    obj = sonine
    for part in name.split(".")[1:]:
        obj = getattr(obj, part)
    return obj


def sections(doc):
    """{section title: its text} of a numpydoc docstring (the text before the first
    section under "")."""
    doc = inspect.cleandoc(doc)
    out, title, lines = {}, "", []
    rows = doc.splitlines()
    i = 0
    while i < len(rows):
        if i + 1 < len(rows) and rows[i].strip() and re.fullmatch(r"-{3,}", rows[i + 1].strip()) \
                and len(rows[i + 1].strip()) == len(rows[i].strip()):
            out[title] = "\n".join(lines)
            title, lines = rows[i].strip(), []
            i += 2
            continue
        lines.append(rows[i])
        i += 1
    out[title] = "\n".join(lines)
    return out


def documented_parameters(text):
    """The names of a Parameters section: its unindented "name : type" lines (and "name"
    alone), several names separated by commas."""
    names = []
    for line in text.splitlines():
        if line and not line[0].isspace():
            head = line.split(" : ")[0].strip()
            names += [n.strip() for n in head.split(",") if n.strip()]
    return names


def signature_parameters(obj):
    target = obj.__init__ if inspect.isclass(obj) and "__init__" in vars(obj) else obj
    if inspect.isclass(obj) and "__init__" not in vars(obj):
        target = obj.__new__
    sig = inspect.signature(target)
    out = []
    for p in sig.parameters.values():
        if p.name in ("self", "cls"):
            continue
        out.append({p.VAR_KEYWORD: "**", p.VAR_POSITIONAL: "*"}.get(p.kind, "") + p.name)
    return out


# math outside a role: a LaTeX command (\alpha, \frac, ...) not inside :math:`...`
_MATH_ROLE = re.compile(r":math:`[^`]*`")
_LATEX = re.compile(r"\\(?:alpha|beta|gamma|lambda|epsilon|omega|sigma|phi|chi|nu|tau|eta|"
                    r"rho|frac|sqrt|mathrm|langle|rangle|int|infty|Delta|pi|le|ge|dots)\b")


def check(name):
    """The defects of the docstring of name, in words (empty: none)."""
    obj = resolve(name)
    doc = inspect.getdoc(obj) if not inspect.isclass(obj) else obj.__doc__
    if not doc or not doc.strip():
        return ["no docstring"]
    sec = sections(doc)
    bad = []
    want = signature_parameters(obj)
    if want and "Parameters" not in sec:
        bad.append("no Parameters section")
    else:
        got = documented_parameters(sec.get("Parameters", ""))
        missing = [p for p in want if p not in got]
        extra = [p for p in got if p not in want]
        if missing:
            bad.append("parameters not documented: %s" % ", ".join(missing))
        if extra:
            bad.append("documented but not parameters: %s" % ", ".join(extra))
    if not inspect.isclass(obj) and "Returns" not in sec and "Yields" not in sec:
        bad.append("no Returns section")
    if "Examples" not in sec or ">>> " not in sec["Examples"]:
        bad.append("no Examples section with doctest lines")
    raw = _LATEX.findall(_MATH_ROLE.sub("", doc))
    if raw:
        bad.append("LaTeX outside a :math: role (not rendered): %s" % ", ".join(sorted(set(raw))))
    return bad


def with_methods(names):
    """names and, after each class, its public methods (those the site's class pages list
    and numpydoc checks; the properties of Estimate's fields are its Parameters)."""
    out = []
    for n in names:
        out.append(n)
        obj = resolve(n)
        if inspect.isclass(obj):
            out += ["%s.%s" % (n, k) for k, v in vars(obj).items()
                    if not k.startswith("_") and inspect.isfunction(v)]
    return out


NAMES = with_methods(n for n in reference_names() if not re.search(r"(Error|Warning)$", n))


@needs_index
def test_reference_lists_the_objects_numpydoc_checks():
    # the functions and classes whose former exclusion from the check is lifted are in it
    for name in ("sonine.spectrum", "sonine.dsmc", "sonine.dsmc_spectrum", "sonine.Estimate",
                 "sonine.Units", "sonine.Units.values", "sonine.Units.spectrum",
                 "sonine.Units.reduce", "sonine.md.md", "sonine.md.mapping"):
        assert name in NAMES, name


@needs_index
@pytest.mark.parametrize("name", NAMES)
def test_reference_docstring_has_numpydoc_sections(name):
    assert check(name) == []


def test_section_check_finds_planted_defects():
    def planted(a, b, **kw):
        r"""Sum.

        Parameters
        ----------
        a : float
            First, \alpha in words.
        c : float
            Not a parameter.
        """
    sonine._planted_for_test = planted
    try:
        bad = check("sonine._planted_for_test")
    finally:
        del sonine._planted_for_test
    assert "parameters not documented: b, **kw" in bad
    assert "documented but not parameters: c" in bad
    assert "no Returns section" in bad
    assert "no Examples section with doctest lines" in bad
    assert any(b.startswith("LaTeX outside a :math: role") for b in bad)
