# SPDX-License-Identifier: GPL-3.0-or-later
"""A small reader for OpenFOAM dictionary files.

It understands what siloFoam's own dictionaries use: ``key value;`` entries
with numbers, words and strings, ``( ... )`` lists, nested ``{ ... }``
sub-dictionaries, ``//`` and ``/* */`` comments and the FoamFile header.
A keyword-level ``$name;`` (merge the sub-dictionary ``name`` of an
enclosing scope) is expanded, and ``#include "file"`` (relative to the
including file, as OpenFOAM does, with $VAR expanded from the environment)
merges the file's entries where it stands; ``#remove name`` (or a list of
names) drops entries of its scope.  A sub-dictionary given twice
merges, as in OpenFOAM's default input mode; other macros and directives (``$var`` values, ``#calc``) are not
understood, and a file using them is refused with a clear error rather
than misread.
"""

import copy
import os
import re

__all__ = ["FoamDictError", "parse", "read", "strip_comments"]


class FoamDictError(ValueError):
    """A dictionary that cannot be read, or an entry that is bad."""


#: A word may end in a parenthesised part without spaces, as OpenFOAM's
#: scheme keywords do (div(rhoPhi,U), interpolate(muEff)): one word
_TOKEN = re.compile(
    r'\s*(?:(?P<str>"[^"]*")|(?P<word>[^\s{}();"]+'
    r'(?:\((?:[^\s{}();"]|\([^\s{}();"]*\))*\))?)|(?P<punct>[{}();]))')


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def _tokens(text):
    pos = 0
    text = strip_comments(text)
    while True:
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            rest = text[pos:].strip()
            if rest:
                raise FoamDictError("cannot read near: %r" % rest[:40])
            return
        pos = m.end()
        yield m.group("str") or m.group("punct") or m.group("word")


def _value(tok):
    if tok.startswith('"'):
        return tok[1:-1]
    try:
        return int(tok)
    except ValueError:
        pass
    try:
        return float(tok)
    except ValueError:
        return tok


def _parse_list(toks):
    out = []
    for tok in toks:
        if tok == ")":
            return out
        if tok == "(":
            out.append(_parse_list(toks))
        elif tok in "{};":
            raise FoamDictError("unexpected %r inside a list" % tok)
        else:
            out.append(_value(tok))
    raise FoamDictError("unterminated list")


def _merge(out, key, value):
    """out[key] = value with OpenFOAM's default input mode (merge): a
    dictionary given again merges into the earlier one, entry by entry;
    any other entry replaces."""
    if isinstance(value, dict) and isinstance(out.get(key), dict):
        for k, v in value.items():
            _merge(out[key], k, v)
    else:
        out[key] = value


#: the tree this package belongs to: $SILOFOAM_DIR where it is not set
_TREE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(
    __file__)), "..", ".."))


def _expand(name):
    """An #include name with its $VAR and ${VAR} expanded from the
    environment, as OpenFOAM does; an unset variable is an error."""
    def var(m):
        key = m.group(1) or m.group(2)
        value = os.environ.get(key, _TREE if key == "SILOFOAM_DIR" else None)
        if value is None:
            raise FoamDictError("#include \"%s\": $%s is not set"
                                % (name, key))
        return value
    return re.sub(r"\$(?:\{(\w+)\}|(\w+))", var, name)


def _parse_dict(toks, top, parents=(), base=None):
    out = {}
    for key in toks:
        if key == "}":
            if top:
                raise FoamDictError("unmatched '}'")
            return out
        if key in "{}();":
            raise FoamDictError("expected a keyword, found %r" % key)
        if key.startswith("$") and len(key) > 1:
            # '$name;' merges the sub-dictionary 'name' of this or an
            # enclosing scope (OpenFOAM's keyword-level macro)
            if next(toks, None) != ";":
                raise FoamDictError("macro %r: only '$name;' is supported"
                                    % key)
            for scope in (out,) + tuple(reversed(parents)):
                if isinstance(scope.get(key[1:]), dict):
                    out.update(copy.deepcopy(scope[key[1:]]))
                    break
            else:
                raise FoamDictError("macro %r: no sub-dictionary %r in scope"
                                    % (key, key[1:]))
            continue
        if key == "#include":
            name = next(toks, None)
            if not name or not name.startswith('"') or base is None:
                raise FoamDictError("#include needs a quoted file name "
                                    "(and a file to be relative to)")
            path = os.path.join(base, _expand(name[1:-1]))
            try:
                with open(path) as f:
                    inc = _parse_dict(iter(_tokens(f.read())), top=True,
                                      parents=parents + (out,),
                                      base=os.path.dirname(path))
            except OSError as err:
                raise FoamDictError("#include %s: %s" % (name, err)) from None
            inc.pop("FoamFile", None)
            for k, v in inc.items():
                _merge(out, k, v)
            continue
        if key == "#remove":
            # '#remove name' or '#remove (a b)': entries of this scope
            tok = next(toks, None)
            names = _parse_list(toks) if tok == "(" else [tok]
            for name in names:
                if not isinstance(name, str) or name in "{}();":
                    raise FoamDictError("#remove needs a keyword or a list "
                                        "of keywords")
                out.pop(name, None)
            continue
        if key.startswith("#"):
            raise FoamDictError("directive %r is not supported here" % key)
        vals = []
        for tok in toks:
            if tok == "{":
                if vals:
                    raise FoamDictError("bad entry %r" % key)
                _merge(out, key, _parse_dict(toks, top=False,
                                             parents=parents + (out,),
                                             base=base))
                break
            if tok == ";":
                out[key] = vals[0] if len(vals) == 1 else vals
                break
            if tok == "(":
                vals.append(_parse_list(toks))
            elif tok in "})":
                raise FoamDictError("unexpected %r in entry %r" % (tok, key))
            else:
                if tok.startswith("$"):
                    raise FoamDictError("macro %r is not supported" % tok)
                vals.append(_value(tok))
        else:
            raise FoamDictError("entry %r has no ';'" % key)
    if not top:
        raise FoamDictError("unterminated sub-dictionary")
    return out


def parse(text, base=None):
    """Parse dictionary text into nested Python dicts and lists; #include
    paths are relative to the folder base."""
    d = _parse_dict(iter(_tokens(text)), top=True, base=base)
    d.pop("FoamFile", None)
    return d


def read(path):
    """Read and parse an OpenFOAM dictionary file."""
    with open(path) as f:
        try:
            return parse(f.read(), base=os.path.dirname(os.path.abspath(path)))
        except FoamDictError as err:
            raise FoamDictError("%s: %s" % (path, err)) from None
