"""Lines, words and variables of an input deck, as LAMMPS and LIGGGHTS read them (src/input.cpp).

An input line is read as the engines read it: a line whose last character (trailing blanks aside) is
``&`` continues on the next; a ``\"\"\"`` left open continues to the line that closes it; ``#`` starts a
comment unless it is inside quotes; ``${name}``, ``$x`` and ``$(expression)`` are substituted — LAMMPS
(29 Sep 2021) inside quotes too, LIGGGHTS 3.8 not inside quotes (both tried); then the line is split into
words, where ``"…"``, ``'…'`` and ``\"\"\"…\"\"\"`` group blanks into one word and are removed.
``include FILE`` reads another file at that place.

Expressions are evaluated by a small parser of their own grammar (numbers, + − * / ^, comparisons,
parentheses, PI, v_name and a few functions), never by ``eval``.
"""

from __future__ import annotations

import math
import operator
import re
from pathlib import Path
from typing import ClassVar

from ..errors import BadInputFile
from .records import Where

MAX_LINE = 100_000  # characters in one (continued) line
MAX_INCLUDE_DEPTH = 16
MAX_SUBSTITUTIONS = 1000  # per line: deeper means a variable defined through itself
MAX_DEPTH = 50  # nested variable references in a formula

# the styles of `variable` skipped until something reads them
SKIPPED_STYLES = {"atom", "atomfile", "python", "vector", "file", "timer"}
# thermo keywords: those known before a run are given values by the reader (step, dt, time, box, atoms)
THERMO = {"step", "elapsed", "elaplong", "dt", "time", "cpu", "tpcpu", "spcpu", "cpuremain", "part", "timeremain",
          "atoms", "temp", "press", "pe", "ke", "etotal", "enthalpy", "evdwl", "ecoul", "epair", "vol", "density",
          "lx", "ly", "lz", "xlo", "xhi", "ylo", "yhi", "zlo", "zhi"}  # fmt: skip


class NotKnownHere(ValueError):
    """A value the engine knows only during a run (a per-atom value, a compute, a fix, a group function, a
    thermo keyword of the run): an expression that needs one is evaluated only when a command dtcalc reads
    uses it, and refused there (:class:`DeferredValue`)."""


class DeferredValue(BadInputFile):
    """A variable or substitution whose value dtcalc cannot know (``chain``: the variables it goes through,
    ``reason``: the value at its end); raised where a command needs it."""

    def __init__(self, source, line, chain, reason):
        self.chain, self.reason = tuple(chain), reason
        names = " → ".join(f"v_{n}" for n in self.chain)
        super().__init__(source, line, f"{names + ': ' if names else ''}{reason}")


class Expression:
    """numbers, + − * / ^, unary ±, comparisons (< <= > >= == !=, && ||, giving 1 or 0), parentheses,
    PI, v_name and the functions of :data:`FUNCTIONS`: a recursive-descent parser."""

    TOKEN = re.compile(
        r"\s*(?:(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|((?:v_\w+|PI|pi|[A-Za-z_]\w*)(?:\[[^\]]*\])*)"
        r"|(\*\*|<=|>=|==|!=|&&|\|\||[-+*/^()<>!,]))"
    )
    FUNCTIONS: ClassVar[dict] = {"sqrt": math.sqrt, "exp": math.exp, "ln": math.log, "log": math.log10,
                                 "sin": math.sin, "cos": math.cos, "tan": math.tan, "abs": abs,
                                 "asin": math.asin, "acos": math.acos, "atan": math.atan, "floor": math.floor,
                                 "ceil": math.ceil, "round": round}  # fmt: skip
    COMPARE: ClassVar[dict] = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
                               "==": operator.eq, "!=": operator.ne}  # fmt: skip

    def __init__(self, text, lookup, thermo=None):
        self.text = text
        self.lookup = lookup
        self.thermo = thermo or {}  # thermo keywords given a value (a region's motion at a chosen step)
        self.tokens = []
        pos = 0
        text = text.strip()
        while pos < len(text):
            match = self.TOKEN.match(text, pos)
            if not match or match.end() == pos:
                raise ValueError(f"cannot read the expression {text!r} at {text[pos : pos + 20]!r}")
            number, name, op = match.groups()
            self.tokens.append(("n", float(number)) if number else ("v", name) if name else ("o", op))
            pos = match.end()
            while pos < len(text) and text[pos].isspace():
                pos += 1
        self.i = 0

    def value(self) -> float:
        result = self._or()
        if self.i != len(self.tokens):
            raise ValueError(f"cannot read the expression {self.text!r}")
        if not math.isfinite(result):
            raise ValueError(f"the expression {self.text!r} is not a finite number")
        return result

    def _peek(self):
        return self.tokens[self.i] if self.i < len(self.tokens) else (None, None)

    def _or(self):
        value = self._and()
        while self._peek() == ("o", "||"):
            self.i += 1
            right = self._and()
            value = float(bool(value) or bool(right))
        return value

    def _and(self):
        value = self._compare()
        while self._peek() == ("o", "&&"):
            self.i += 1
            right = self._compare()
            value = float(bool(value) and bool(right))
        return value

    def _compare(self):
        value = self._sum()
        while self._peek()[0] == "o" and self._peek()[1] in self.COMPARE:
            op = self.tokens[self.i][1]
            self.i += 1
            value = float(self.COMPARE[op](value, self._sum()))
        return value

    def _sum(self):
        value = self._product()
        while self._peek() in (("o", "+"), ("o", "-")):
            op = self.tokens[self.i][1]
            self.i += 1
            value = value + self._product() if op == "+" else value - self._product()
        return value

    def _product(self):
        value = self._unary()
        while self._peek() in (("o", "*"), ("o", "/")):
            op = self.tokens[self.i][1]
            self.i += 1
            right = self._unary()
            if op == "/" and right == 0:
                raise ValueError(f"division by zero in {self.text!r}")
            value = value * right if op == "*" else value / right
        return value

    def _unary(self):
        if self._peek() in (("o", "-"), ("o", "+"), ("o", "!")):
            op = self.tokens[self.i][1]
            self.i += 1
            value = self._unary()
            return -value if op == "-" else (float(not value) if op == "!" else value)
        return self._power()

    def _power(self):
        base = self._atom()
        if self._peek() in (("o", "^"), ("o", "**")):
            self.i += 1
            exponent = self._unary()  # right-associative
            try:
                result = base**exponent
            except (OverflowError, ZeroDivisionError):
                raise ValueError(f"{base:g}^{exponent:g} is out of range, in {self.text!r}") from None
            if isinstance(result, complex):
                raise ValueError(f"{base:g}^{exponent:g} is not a real number, in {self.text!r}")
            return result
        return base

    def _atom(self):
        kind, value = self._peek()
        self.i += 1
        if kind == "n":
            return value
        if kind == "v":
            if value in self.FUNCTIONS:
                if self._peek() != ("o", "("):
                    raise ValueError(f"{value} needs an argument in {self.text!r}")
                argument = self._atom()
                try:
                    return float(self.FUNCTIONS[value](argument))
                except (ValueError, OverflowError):
                    raise ValueError(f"{value}({argument:g}) is not defined, in {self.text!r}") from None
            if "[" in value:  # vx[1], x[2], c_ID[1], f_ID[2], v_name[3]: per-atom or vector values
                raise NotKnownHere(f"{value} is a per-atom or vector value, known to the engine only during a run")
            if value.startswith(("c_", "f_")):
                kind = "compute" if value[0] == "c" else "fix"
                raise NotKnownHere(f"{value} is a {kind}'s value, known to the engine only during a run")
            if value.startswith("v_"):
                return self.lookup(value[2:])
            if value in ("PI", "pi"):
                return math.pi
            if value in self.thermo:
                return self.thermo[value]
            if value in THERMO:
                raise NotKnownHere(f"{value} is a thermo keyword known to the engine only during a run")
            if self._peek() == ("o", "("):  # count(all), mass(g), xcm(g,x), bound(…): LAMMPS' group functions
                raise NotKnownHere(f"{value}(…) is a group or special function, evaluated by the engine")
            raise ValueError(f"{value} is not a function or name dtcalc evaluates, in {self.text!r}")
        if (kind, value) == ("o", "("):
            inner = self._or()
            if self._peek() != ("o", ")"):
                raise ValueError(f"a parenthesis is not closed in {self.text!r}")
            self.i += 1
            return inner
        raise ValueError(f"cannot read the expression {self.text!r}")


def format_number(value: float) -> str:
    """A number as the engines substitute it (``%.15g``)."""
    return f"{value:.15g}"


def _quote_at(line: str, i: int) -> str | None:
    if line.startswith('"""', i):
        return '"""'
    if line[i] in "\"'":
        return line[i]
    return None


def strip_comment(line: str) -> str:
    """The line up to a ``#`` that is not inside quotes."""
    i, n = 0, len(line)
    while i < n:
        quote = _quote_at(line, i)
        if quote:
            end = line.find(quote, i + len(quote))
            if end < 0:
                return line
            i = end + len(quote)
            continue
        if line[i] == "#":
            return line[:i]
        i += 1
    return line


def split_words(line: str) -> list[str]:
    """Words as the engines' ``nextword`` splits them: a word that starts with a quote runs to its closing
    quote, which must end the word; the quotes are removed. Raises ValueError for an unbalanced quote."""
    words = []
    i, n = 0, len(line)
    while i < n:
        if line[i].isspace():
            i += 1
            continue
        quote = _quote_at(line, i)
        if quote:
            end = line.find(quote, i + len(quote))
            if end < 0:
                raise ValueError("a quote is not closed")
            after = end + len(quote)
            if after < n and not line[after].isspace():
                raise ValueError("a closing quote is not followed by a blank")
            words.append(line[i + len(quote) : end])
            i = after
            continue
        j = i
        while j < n and not line[j].isspace():
            j += 1
        words.append(line[i:j])
        i = j
    return words


def deck_text(data: bytes, name: str) -> str:
    """The text of a deck read as bytes, as the engines read it: a byte that is not UTF-8 inside a comment is
    part of the comment (replaced); outside one it is refused, naming the file and the line."""
    if b"\x00" in data:
        return data.decode("utf-8", errors="replace")  # refused as binary by the reader, naming it so
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        pass
    lines = []
    for number, raw in enumerate(data.split(b"\n"), 1):
        try:
            lines.append(raw.decode("utf-8"))
            continue
        except UnicodeDecodeError as exc:
            bad = exc.start
        head = raw[:bad].decode("utf-8")  # the valid text before the first bad byte
        code = strip_comment(head)
        if len(code) == len(head):  # no comment has started before the byte
            raise BadInputFile(name, number, f"the byte 0x{raw[bad]:02x} is not UTF-8 text, outside a comment: "
                               "not an input deck dtcalc can read (save the file as UTF-8)")  # fmt: skip
        lines.append(code + raw[len(code.encode("utf-8")) :].decode("utf-8", errors="replace"))
    return "\n".join(lines)


class Variable:
    """One ``variable``: its style, its (first) value or formula, where it was defined."""

    __slots__ = ("style", "text", "where")

    def __init__(self, style: str, text: str, where: Where | None):
        self.style, self.text, self.where = style, text, where


class Preprocessor:
    """Lines of a deck and its includes as (Where, words), variables substituted; the variables too.

    ``overrides`` are ``--var NAME VALUE`` pairs: defined before the deck, as ``lmp -var`` does, and
    kept whatever the deck defines under the same name."""

    def __init__(self, overrides: dict[str, str] | None = None, quotes_protect: bool = False):
        self.quotes_protect = quotes_protect  # LIGGGHTS: no substitution inside quotes
        self.variables: dict[str, Variable] = {}
        self.locked = set()
        for name, value in (overrides or {}).items():
            self.variables[name] = Variable("index", value, None)
            self.locked.add(name)
        self.includes: list[str] = []
        # thermo keywords known before a run (LAMMPS' thermo.cpp evaluates them between runs too): the
        # reader sets dt, the box and the atom count as the deck gives them, and step and time after runs
        self.thermo: dict[str, float] = {"step": 0.0, "time": 0.0, "elapsed": 0.0, "elaplong": 0.0}
        self.deferred: DeferredValue | None = None  # the last line's substitution that waits for a run

    def defer(self, name: str, deferred: DeferredValue, where: Where) -> None:
        """``variable NAME …`` whose own line needs a value known only during a run: NAME stands for it."""
        if name not in self.locked:
            self.variables[name] = Variable("deferred", deferred, where)

    # -- variables

    def define(self, where: Where, args: list[str]) -> str | None:
        """``variable NAME STYLE ARGS``; returns a note or None."""
        if len(args) < 2:
            raise BadInputFile(where.file, where.line, "variable: NAME STYLE VALUE expected")
        name, style, rest = args[0], args[1], args[2:]
        if not re.fullmatch(r"[A-Za-z0-9_]+", name):
            raise BadInputFile(where.file, where.line, f"variable {name!r}: a name of letters, digits and _")
        if style == "delete":
            self.variables.pop(name, None)
            return None
        if name in self.locked:
            return f"{where}: variable {name}: kept at its --var value {self.variables[name].text!r}"
        old = self.variables.get(name)
        if not rest and style not in SKIPPED_STYLES:
            raise BadInputFile(where.file, where.line, f"variable {name} {style}: a value is expected")
        if style == "equal":
            self.variables[name] = Variable("equal", " ".join(rest), where)
        elif style in ("index", "world", "universe", "uloop"):
            if old is not None and old.style == style:
                return None  # the engines ignore an index variable defined again
            self.variables[name] = Variable(style, rest[0], where)
        elif style == "loop":
            if old is not None and old.style == "loop":
                return None
            first = rest[0] if len(rest) >= 2 and rest[1] not in ("pad",) else "1"
            self.variables[name] = Variable("loop", first, where)
        elif style in ("string", "internal", "format"):
            self.variables[name] = Variable(style, rest[0] if style != "format" else rest[-1], where)
            if style == "format":  # variable NAME format OTHER FMT: the other's value
                self.variables[name] = Variable("equal", f"v_{rest[0]}", where)
        elif style == "getenv":
            import os

            self.variables[name] = Variable("string", os.environ.get(rest[0], ""), where)
        elif style in SKIPPED_STYLES:
            self.variables[name] = Variable(style, " ".join(rest), where)
        else:
            raise BadInputFile(where.file, where.line, f"variable {name} {style}: not a variable style of the engines")
        return None

    def _get(self, name: str, where: Where) -> Variable:
        variable = self.variables.get(name)
        if variable is None:
            raise BadInputFile(where.file, where.line, f"variable {name} is not defined")
        if variable.style == "deferred":
            raise DeferredValue(where.file, where.line, (name, *variable.text.chain), variable.text.reason)
        if variable.style in SKIPPED_STYLES:
            defined = f" (defined at {variable.where})" if variable.where else ""
            article = "an" if variable.style[0] in "aeiou" else "a"
            raise BadInputFile(
                where.file, where.line, f"variable {name} is {article} {variable.style} variable{defined}: dtcalc "
                "does not evaluate it, and this command needs its value"
            )  # fmt: skip
        return variable

    def value(self, name: str, where: Where, depth: int = 0, thermo=None) -> float:
        """The number ``v_name`` stands for (``thermo``: values of thermo keywords such as ``step``)."""
        if depth > MAX_DEPTH:
            raise BadInputFile(where.file, where.line, f"variable {name} is defined through itself")
        variable = self._get(name, where)
        known = {**self.thermo, **(thermo or {})}
        try:
            if variable.style != "equal":
                try:
                    return float(variable.text)
                except ValueError:
                    pass
            return Expression(variable.text, lambda n: self.value(n, where, depth + 1, thermo), known).value()
        except DeferredValue as exc:  # through another variable: this one heads the chain
            raise DeferredValue(where.file, where.line, (name, *exc.chain), exc.reason) from None
        except BadInputFile:
            raise
        except NotKnownHere as exc:
            raise DeferredValue(where.file, where.line, (name,), str(exc)) from None
        except ValueError as exc:
            raise BadInputFile(where.file, where.line, f"variable {name}: {exc}") from None

    def text(self, name: str, where: Where) -> str:
        """What ``${name}`` is replaced with."""
        variable = self._get(name, where)
        if variable.style == "equal":
            return format_number(self.value(name, where))
        return variable.text

    def evaluate(self, expression: str, where: Where) -> float:
        try:
            return Expression(expression, lambda n: self.value(n, where), self.thermo).value()
        except BadInputFile:
            raise
        except NotKnownHere as exc:
            raise DeferredValue(where.file, where.line, (), f"$({expression}): {exc}") from None
        except ValueError as exc:
            raise BadInputFile(where.file, where.line, str(exc)) from None

    def substitute(self, line: str, where: Where) -> str:
        """``${name}``, ``$x`` and ``$(expr)`` (LIGGGHTS: outside quotes only), as the engines do before
        splitting words."""
        fail = lambda message: BadInputFile(where.file, where.line, message)  # noqa: E731
        count, i = 0, 0
        out = line
        while i < len(out):
            quote = _quote_at(out, i) if self.quotes_protect else None
            if quote:
                end = out.find(quote, i + len(quote))
                i = len(out) if end < 0 else end + len(quote)
                continue
            if out[i] != "$":
                i += 1
                continue
            count += 1
            if count > MAX_SUBSTITUTIONS:
                raise fail("too many substitutions: a variable is defined through itself")
            nxt = out[i + 1 : i + 2]
            if nxt == "{":
                j = out.find("}", i)
                if j < 0:
                    raise fail("a ${ is not closed")
                replacement, end = self.text(out[i + 2 : j], where), j + 1
            elif nxt == "(":
                depth, j = 0, i + 1
                while j < len(out):
                    depth += {"(": 1, ")": -1}.get(out[j], 0)
                    if depth == 0:
                        break
                    j += 1
                if depth:
                    raise fail("a $( is not closed")
                expression, end = out[i + 2 : j], j + 1
                fmt = None
                if ":" in expression:  # $(expr:%fmt)
                    expression, fmt = expression.rsplit(":", 1)
                value = self.evaluate(expression, where)
                replacement = format_number(value)
                if fmt and re.fullmatch(r"%[-+ 0#]*\d*(?:\.\d+)?[eEfgG]", fmt):
                    replacement = fmt % value
            elif nxt.isalnum() or nxt == "_":
                replacement, end = self.text(nxt, where), i + 2
            else:
                raise fail(f"cannot read the substitution at {out[i : i + 10]!r}")
            out = out[:i] + replacement + out[end:]  # the replacement is read again, as the engines do
            if len(out) > MAX_LINE:
                raise fail("the line grows past 100,000 characters: a variable is defined through itself")
        return out

    # -- lines

    def lines(self, path: Path | None, text: str, depth: int = 0):
        """(Where, words) of each command; ``variable`` commands are yielded too (the reader defines them)."""
        name = "<stdin>" if path is None else str(path)
        if "\x00" in text:
            raise BadInputFile(name, 1, "the file is binary, not a text input deck")
        pending, start = "", None
        for number, raw in enumerate(text.splitlines(), 1):
            if len(raw) > MAX_LINE:
                raise BadInputFile(name, number, "the line is longer than 100,000 characters")
            if start is None:
                start = number
            stripped = raw.rstrip()
            if stripped.endswith("&"):
                pending += stripped[:-1] + " "
            else:
                pending += raw
                if pending.count('"""') % 2:  # an open triple quote runs on to the line that closes it
                    pending += "\n"
                else:
                    full, pending = pending, ""
                    where, start = Where(name, start), None
                    yield from self._command(where, full, path, depth)
                    continue
            if len(pending) > MAX_LINE:
                raise BadInputFile(name, start, "the continued line is longer than 100,000 characters")
        if pending.strip():
            where = Where(name, start)
            if depth > 0:
                raise BadInputFile(name, start, "the included file ends inside a continued line or a quote: "
                                   "an include must be a deck of whole commands on its own")  # fmt: skip
            if pending.count('"""') % 2:
                raise BadInputFile(name, start, 'a """ is not closed before the end of the file')
            yield from self._command(where, pending, path, depth)

    def _command(self, where: Where, full: str, path: Path | None, depth: int):
        line = strip_comment(full)
        if not line.strip():
            return
        self.deferred = None
        try:
            line = self.substitute(line, where)
        except DeferredValue as exc:  # the reader decides: refused where a command it reads needs the value
            self.deferred = exc
        try:
            words = split_words(line)
        except ValueError as exc:
            raise BadInputFile(where.file, where.line, f"{exc}: the words of the line cannot be told apart") from None
        if not words:
            return
        if words[0] == "include":
            if self.deferred is not None:
                raise self.deferred
            if len(words) != 2:
                raise BadInputFile(where.file, where.line, "include: one file name expected")
            if depth >= MAX_INCLUDE_DEPTH:
                raise BadInputFile(where.file, where.line, "include: files include each other too deeply")
            base = Path(".") if path is None else path.parent
            target = base / words[1]
            try:
                data = target.read_bytes()
            except OSError as exc:
                raise BadInputFile(
                    where.file, where.line, f"include: cannot read {words[1]}: {exc.strerror or exc}"
                ) from None
            included = deck_text(data, str(target))
            if "\x00" in included:
                raise BadInputFile(where.file, where.line, f"include {words[1]}: the file is binary, not a deck")
            self.includes.append(str(target))
            yield from self.lines(target, included, depth + 1)
            return
        yield where, words


__all__ = [
    "DeferredValue",
    "Expression",
    "NotKnownHere",
    "Preprocessor",
    "deck_text",
    "format_number",
    "split_words",
    "strip_comment",
]
