#!/usr/bin/env python3
"""Generate (or check) tests/data/xacro_eval_cases.jsonl with the reference xacro.

Usage:
    python gen_xacro_eval_cases.py            # write the .jsonl next to this file
    python gen_xacro_eval_cases.py --check    # exit 1 if the committed file differs

Each line is {"kind", "input", "expect"} or {"kind", "input", "error"} where
error is the Python exception class name. Kinds:
    expr     xacro.safe_eval(input, table) then str()
    text     xacro.eval_text(input, table) then str()  (plus "type" of the result)
    literal  xacro.Table._eval_literal(input) then repr()
    yaml     yaml.safe_load with xacro's unit constructors, then str()

The table holds xacro's global symbols plus the properties in PROPS.
"""
import json
import os
import sys
import tempfile
import warnings

warnings.simplefilter("ignore")

import xacro  # noqa: E402

PROPS = {
    "a": 1,
    "b": 2.5,
    "s": "hello",
    "l": [1, 2, 3],
    "d": {"k": 1, "j": "x"},
    "t": (1, "a"),
    "flag": True,
    "fmt": "{:.3f}",
    "name": "arm",
}

EXPR = r"""
1
-1
1 + 2
7 - 10
3 * 4
7 / 2
6 / 3
7 // 2
-7 // 2
7 // -2
7 % 3
-7 % 3
7 % -3
2 ** 10
2 ** -1
(-2) ** 3
-2 ** 2
2 ** 3 ** 2
10 ** -2
7.5 // 2
-7.5 // 2
7.5 % 2
-7.5 % 2
7.5 % -2
1e-3
1E5
1.5e300 * 1e10
0.1 + 0.2
1 / 3
2 / 3
100.0
1e16
1e15
123456789.0 * 10
0.0001
0.00001
-0.0
1_000
0x1F
0o17
0b101
.5
5.
3.14159
1/7.0
10 ** 15
10 ** 18
2 ** 62
-(2 ** 62) * 2
int(3.9)
int(-3.9)
int('42')
int(' -17 ')
int('1_000')
int('ff', 16)
int('0x1f', 0)
float('1.5')
float(' 2 ')
float('inf')
float('-inf')
float('nan')
float('1e-3')
float(3)
str(1.0)
str(1e-7)
str(True)
str(None)
str([1, 'a', 2.0])
str((1,))
bool(0)
bool('')
bool('0')
bool([])
bool([0])
round(2.5)
round(3.5)
round(-2.5)
round(0.5)
round(1.5)
round(2.675, 2)
round(0.125, 2)
round(0.375, 2)
round(1234.5678, -2)
round(25, -1)
round(35, -1)
round(1.23456, 3)
round(7)
round(2.5, 0)
abs(-3)
python.abs(-3)
python.abs(-2.5)
min(3, 1, 2)
max(3, 1, 2)
min([4, 5, 0.5])
max('abc')
max([1, 5, 3], key=lambda x: -x)
len('hello')
len([1, 2])
len(d)
python.sum([1, 2, 3])
python.sum([0.1] * 10)
python.sum([1, 2], 10)
python.any([0, 0, 1])
python.all([1, 0])
python.divmod(7, -2)
python.divmod(7.5, 2)
python.ord('A')
python.repr('x')
python.repr("it's")
list(python.reversed([1, 2, 3]))
list(python.zip([1, 2], 'ab'))
list(python.enumerate('ab'))
list(python.enumerate('ab', 1))
list(map(lambda x: x * 2, [1, 2]))
list(python.filter(None, [0, 1, 2]))
python.sorted([3, 1, 2])
python.sorted([3, 1, 2], reverse=True)
python.sorted(['b', 'A', 'a'])
python.sorted(d.items())
list(python.range(5))
list(python.range(1, 10, 3))
list(python.range(5, 0, -2))
python.range(3)
python.range(0, 10, 2)
python.tuple([1, 2])
python.isinstance(1, int)
python.isinstance(True, int)
python.isinstance(1.0, int)
python.isinstance('a', (int, str))
python.type(1) == int
str(python.type(1.5))
dict(a=1, b=2)
dict([('x', 1), ('y', 2)])
list('abc')
1 < 2
1 < 2 < 3
3 > 2 > 2
1 == 1.0
1 != 2
'a' < 'b'
[1, 2] < [1, 3]
(1, 2) == (1, 2)
[1, 2] == (1, 2)
None == None
None is None
1 is not None
2 in [1, 2]
2 not in [1, 2]
'el' in 'hello'
'k' in d
1 in d
True and 2
0 and 2
0 or 'x'
'' or []
not 0
not 'a'
1 if True else 2
'a' if 0 else 'b'
'a' + 'b'
'ab' * 3
3 * 'ab'
'ab' * -1
[1] * 3
[1, 2] + [3]
(1,) + (2,)
'abc'[1]
'abc'[-1]
'abcdef'[1:4]
'abcdef'[::2]
'abcdef'[::-1]
'abcdef'[-2:]
'abcdef'[:-2]
[1, 2, 3, 4][1:3]
[1, 2, 3, 4][::-2]
[1, 2, 3][5:]
(1, 2, 3)[1:]
python.range(10)[2:8:3]
l[0]
l[-1]
d['k']
d.get('k')
d.get('z')
d.get('z', 0)
list(d.keys())
list(d.values())
d.keys()
d.items()
t[1]
'Hello'.upper()
'Hello'.lower()
'hello world'.title()
'hello'.capitalize()
'  pad  '.strip()
'xxpadxx'.strip('x')
'  pad'.lstrip()
'pad  '.rstrip()
'a,b,,c'.split(',')
'a b  c'.split()
'a b c'.split(None, 1)
'a,b,c'.rsplit(',', 1)
'-'.join(['a', 'b'])
''.join(['x', 'y', 'z'])
'aaa'.replace('a', 'b')
'aaa'.replace('a', 'b', 2)
'hello'.startswith('he')
'hello'.endswith('lo')
'hello'.startswith(('x', 'h'))
'hello'.find('l')
'hello'.rfind('l')
'hello'.find('z')
'hello'.index('e')
'hello'.count('l')
'{} and {}'.format(1, 'x')
'{0}{1}{0}'.format('a', 'b')
'{:.2f}'.format(3.14159)
'{:>6}'.format('x')
'{:<4}|'.format('x')
'{:^5}'.format('x')
'{:05.1f}'.format(2.25)
'{:+d}'.format(5)
'{:,}'.format(1234567)
'{:e}'.format(12345.678)
'{:g}'.format(0.0000123)
'{:g}'.format(123456789)
'{:%}'.format(0.25)
'{:x}'.format(255)
'{:#x}'.format(255)
'{:b}'.format(5)
'{!r}'.format('a')
'{name}'.format(name='n')
'{:.3}'.format(1.0)
'{:.3}'.format(1234.5)
'{}'.format(1e-5)
fmt.format(b)
'%s' % 5
'%d' % 3.9
'%5.2f' % 3.14159
'%-5d|' % 42
'%05d' % 42
'%x' % 255
'%e' % 1.5
'%g' % 0.0001
'%g' % 1e-5
'%s and %s' % ('a', 'b')
'%r' % 'a'
'%(a)s' % dict(a=1)
'%.3s' % 'abcdef'
'%+.1f' % 2.0
'%%'
'100%%' % ()
'%c' % 65
'a%sb' % [1, 2]
'x'.zfill(3)
'-5'.zfill(4)
'ab'.center(6, '*')
'ab'.ljust(4, '.')
'ab'.rjust(4)
'a=b'.partition('=')
'abc'.isdigit()
'123'.isdigit()
'abc'.isalpha()
'Ab'.isupper()
pi
math.pi
e
tau
inf
-inf
nan
math.sqrt(2)
sqrt(16)
math.sin(pi / 2)
cos(0)
math.atan2(1, 1)
math.degrees(pi)
radians(180)
math.floor(2.7)
math.ceil(2.1)
math.floor(-2.5)
math.trunc(-2.7)
math.fabs(-3)
math.pow(2, 10)
math.hypot(3, 4)
math.hypot(1, 1)
math.hypot(1, 2, 3)
math.dist([0, 0], [3, 4])
math.log(math.e)
math.log(8, 2)
math.log10(1000)
math.log2(8)
math.exp(1)
math.fmod(7, 3)
math.fmod(-7, 3)
math.copysign(3, -0.0)
math.isclose(1.0, 1.0 + 1e-10)
math.isnan(nan)
math.isinf(inf)
math.factorial(10)
math.gcd(12, 18)
math.fsum([0.1] * 10)
math.prod([1, 2, 3, 4])
math.modf(2.5)
math.frexp(8.0)
math.ldexp(0.5, 4)
math.remainder(7, 2)
math.comb(5, 2)
math.isqrt(17)
[x * 2 for x in [1, 2, 3]]
[x for x in python.range(10) if x % 3 == 0]
[(x, y) for x in [1, 2] for y in 'ab']
[k for k, v in d.items()]
[c.upper() for c in 'abc']
python.sum(x * x for x in [1, 2, 3])
(lambda x: x + 1)(2)
(lambda x, y=10: x * y)(3)
(lambda: 5)()
list(map(lambda a, b: a + b, [1, 2], [3, 4]))
python.sorted(['bb', 'a', 'ccc'], key=len)
a + b
s.upper()
s[1:3]
l + [4]
flag and 'yes'
name + '_link'
'%s_joint' % name
a * 2 + b
[1, 2][a]
(1, 2)
()
[]
[1, [2, [3]]]
dict()
[None, True, False]
[1.0, 0.5, 1e-8]
('a',)
'a' 'b'
"double"
'it\'s'
"quote\"s"
'tab\tnew\nline'
'\x41\u00e9'
r'raw\n'
'''tri'''
'é'
[s, 'x']
1 + True
True + True
-True
~5
5 & 3
5 | 3
5 ^ 3
1 << 10
-16 >> 2
0.1 * 3
1.1 + 2.2
3 * 1.1
1e308 * 10
-1e308 * 10
2.0 ** 0.5
4 ** 0.5
1e-320
5e-324
2 ** 53 + 1.0
float(2 ** 53) == 2 ** 53
9007199254740993 == 9007199254740992.0
1 / 2 * 2
10 / 4
7.0 // 0.5
1 + 'a'
'a' + 1
[1] + 'a'
1 / 0
1 // 0
1 % 0
1.0 / 0
1.0 % 0.0
0.0 ** -1
undefined_name
abs(-1)
sum([1])
'a' < 1
len(5)
int('x')
int('1.5')
float('abc')
[1][5]
'abc'[10]
d['missing']
(1).foo
'a'.bar
math.sqrt(-1)
math.log(0)
python.range(0, 10, 0)
[1, 2][1:2:0]
(lambda x: x)()
(lambda x: x)(1, 2)
5()
__import__('os')
''.__class__
x.__len__
1 +
(1, 2
'unterminated
1 2
[1, 2][::1.5]
'%d' % 'a'
'%s %s' % ('a',)
'%s' % ('a', 'b')
math.factorial(-1)
min([])
python.ord('ab')
'{}'.format()
'{:d}'.format('a')
[x for x in 5]
{'a': 1}
{'a': 1, 'b': [1, 2]}['b']
{}
{1: 'x', 'y': 2.5}
dict(d, z=3)
""".strip().split("\n")

TEXT = r"""
plain text
${1 + 2}
${0.1 + 0.2}
${'a'}
${[1, 2]}
${1.0}
${a} and ${b}
x${a}y
${a}${a}
$${a}
$$${a}
$$$(arg x)
$(arg x)
$(arg x)_$(arg y)
${$(arg x) + 1}
$(arg ${'x'})
$(eval 1 + 2)
$(eval x + 1)
$(eval x * 2.5)
$(eval y + '_suffix')
$(eval true and pi > 3)
$(eval flag)
$(optenv CAPSTAN_SURELY_UNSET_VAR default value)
$(optenv CAPSTAN_SURELY_UNSET_VAR)
a $ b
cost: 5$
$
${s}_${a * 10}
${True}
${None}
${flag}
${d}
${(1,)}
${'%.2f' % b}
${'
${1 +}
$$
a$$b
$(unknown cmd)
$(arg missing)
${undefined}
${1/0}
$(env CAPSTAN_SURELY_UNSET_VAR)
$(eval __import__)
${''}
${" spaced "}
${ 1 + 1 }
""".strip("\n").split("\n")

LITERAL = r"""
1
-3
1.5
1e3
1_000
'quoted'
'q u o t e d'
"double"
True
true
False
false
TRUE
yes
inf
nan
 12 
0x10
1.
.5
abc
a_b
''
'
1 2
007
+5
""".strip("\n").split("\n")

YAML = [
    "a: 1\nb: 2.5\nc: hello",
    "a: yes\nb: no\nc: on\nd: off\ne: ~\nf: null\ng:",
    "a: 1e3\nb: 1.0e+3\nc: 1.0e3\nd: .5\ne: -.5\nf: 1.",
    "a: 0x1f\nb: 017\nc: 0b101\nd: 1_000\ne: 1:30\nf: 1:30.5",
    "a: .inf\nb: -.inf\nc: .nan\nd: .Inf",
    "a: '1'\nb: \"2\"\nc: !!str 3\nd: !!float 4",
    "- 1\n- [2, 3]\n- {x: 1}",
    "a: !degrees 180\nb: !radians 1\nc: !degrees 90*2",
    "a: !millimeters 5\nb: !foot 1\nc: !inches 2\nd: !meters 3",
    "a: !degrees pi\nb: !millimeters 1e3",
    "base: &b {x: 1, y: 2}\nd:\n  <<: *b\n  y: 3",
    "a: [1, 2, 3]\nb: &x hello\nc: *x",
    "",
    "- a\n- b",
    "a: 2001-12-14",
    "a: !degrees 1 +",
]


def make_table():
    t = xacro.Table(xacro._global_symbols)
    for k, v in PROPS.items():
        t._setitem(k, v, unevaluated=False)
    return t


def run_expr(src):
    xacro.init_stacks(None)
    return str(xacro.safe_eval(src, make_table()))


def run_text(src):
    xacro.init_stacks(None)
    xacro.substitution_args_context["arg"] = {"x": "5", "y": "hello", "flag": "true"}
    v = xacro.eval_text(src, make_table())
    return str(v), type(v).__name__


def run_literal(src):
    return repr(xacro.Table._eval_literal(src))


def run_yaml(src):
    xacro.init_stacks(None)
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(src)
        path = f.name
    try:
        return str(xacro.load_yaml(path))
    finally:
        os.unlink(path)


def err_name(e):
    # XacroException wraps the original exception; report the innermost class.
    while isinstance(e, xacro.XacroException) and e.exc is not None:
        e = e.exc
    return type(e).__name__


def record(kind, src, fn):
    row = {"kind": kind, "input": src}
    try:
        r = fn(src)
        if isinstance(r, tuple):
            row["expect"], row["type"] = r
        else:
            row["expect"] = r
    except Exception as e:  # noqa: BLE001
        row["error"] = err_name(e)
    return json.dumps(row, ensure_ascii=False)


def generate():
    rows = [record("expr", e, run_expr) for e in EXPR]
    rows += [record("text", t, run_text) for t in TEXT]
    rows += [record("literal", t, run_literal) for t in LITERAL]
    rows += [record("yaml", y, run_yaml) for y in YAML]
    return "\n".join(rows) + "\n"


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "xacro_eval_cases.jsonl")
    os.environ.pop("CAPSTAN_SURELY_UNSET_VAR", None)
    devnull = open(os.devnull, "w")
    old = sys.stderr
    sys.stderr = devnull
    try:
        data = generate()
    finally:
        sys.stderr = old
    if "--check" in sys.argv:
        with open(out, encoding="utf-8") as f:
            committed = f.read()
        if committed != data:
            for i, (x, y) in enumerate(zip(committed.splitlines(), data.splitlines())):
                if x != y:
                    print(f"line {i + 1} differs:\n  committed: {x}\n  oracle:    {y}")
            sys.exit(1)
        print("oracle agrees with committed cases")
        return
    with open(out, "w", encoding="utf-8") as f:
        f.write(data)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
