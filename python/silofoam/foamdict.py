"""A small reader for OpenFOAM dictionary files.

It understands what siloFoam's own dictionaries use: ``key value;`` entries
with numbers, words and strings, ``( ... )`` lists, nested ``{ ... }``
sub-dictionaries, ``//`` and ``/* */`` comments and the FoamFile header.
A keyword-level ``$name;`` (merge the sub-dictionary ``name`` of an
enclosing scope) is expanded; other macros (``$var`` values, ``#include``)
are not; a file using them is
refused with a clear error rather than misread.
"""

import copy
import re

__all__ = ["FoamDictError", "parse", "read"]


class FoamDictError(ValueError):
    """A dictionary that cannot be read, or an entry that is bad."""


_TOKEN = re.compile(
    r'\s*(?:(?P<str>"[^"]*")|(?P<punct>[{}();])|(?P<word>[^\s{}();"]+))')


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def _tokens(text):
    pos = 0
    text = _strip_comments(text)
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


def _parse_dict(toks, top, parents=()):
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
        if key.startswith("#"):
            raise FoamDictError("directive %r is not supported here" % key)
        vals = []
        for tok in toks:
            if tok == "{":
                if vals:
                    raise FoamDictError("bad entry %r" % key)
                out[key] = _parse_dict(toks, top=False,
                                       parents=parents + (out,))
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


def parse(text):
    """Parse dictionary text into nested Python dicts and lists."""
    d = _parse_dict(iter(_tokens(text)), top=True)
    d.pop("FoamFile", None)
    return d


def read(path):
    """Read and parse an OpenFOAM dictionary file."""
    with open(path) as f:
        try:
            return parse(f.read())
        except FoamDictError as err:
            raise FoamDictError("%s: %s" % (path, err)) from None
