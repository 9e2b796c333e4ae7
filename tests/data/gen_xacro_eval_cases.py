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
'%.0f' % 0.5
'%.0f' % 1.5
'%.0f' % 2.5
'%.1f' % 0.25
'%.1f' % 0.35
'%.2f' % 1.005
'%.3e' % 12345.6789
'%10.4f|' % -3.14159
'% d' % 5
'%#x' % 255
'%o' % 8
'%5s|' % 'ab'
'%-5s|' % 'ab'
'{:10.3e}'.format(-12345.678)
'{:=+10.2f}'.format(3.5)
'{:*^11}'.format('mid')
'{:_}'.format(10**9)
'{:,.2f}'.format(1234567.891)
'{:.0%}'.format(0.125)
'{:g}'.format(1e16)
'{:g}'.format(123456.0)
'{:g}'.format(1234567.0)
'{:.10g}'.format(0.1)
'{:G}'.format(1e-10)
'{:.2}'.format(0.0001234)
'{:.1}'.format(0.05)
'{:n}'.format(1234)
'{:08.3f}'.format(-1.5)
'{:+}'.format(1.5)
'{:}'.format(2.0)
'{:5}'.format(1.5)
'{:5}'.format(True)
'{:d}'.format(True)
'{:.2f}'.format(1)
'{:x}'.format(-255)
'{:c}'.format(97)
'{0[0]}'.format([5, 6])
'{0[k]}'.format(dict(k='v'))
round(1e300, 2)
round(-0.5)
round(0.5, 0)
round(-1.5, 0)
round(2.5, -1)
round(15, -1)
round(-25, -1)
round(1.23456789e-5, 8)
round(123.456, -1)
round(5e-324, 400)
str(round(1.0000000000000002, 15))
1e22
1e21
123456789012345678.0
0.1 + 0.7
1/3*3
2**0.5 * 2**0.5
10 / 3
-1e-7
1.7976931348623157e308
2.2250738585072014e-308
float('1e400')
-float('nan')
int(1e18)
int(-1e18)
int(9.2e18)
9223372036854775807 + 0
(-2)**63
abs(-9223372036854775807-1)
7 // -1
-9223372036854775807 // 2
5 % -3
-5 % 3
-5.5 % 3
5.5 % -3
0.0 % 5
-0.0 % 5
-1 % 5.0
divmod(-7, 2)
python.divmod(-7.5, 2)
python.divmod(7, 0.5)
1e300 * 1e300
-(1e300 * 1e300)
(1e300*1e300) - (1e300*1e300)
2.0 ** 1024
0 ** 0
0.0 ** 0
2 ** -2
(-2) ** -1
True ** 2
'%s' % None
'%s' % [1, 'a']
'%s' % (1,)
'%s %s' % [1, 2]
'%(x)s-%(y)d' % dict(x='a', y=2)
'%d%%' % 50
'%.2f' % True
'%i' % 3
'%5.1s|' % 'abc'
'%*d' % (5, 3)
'%-+5d|' % 3
'%e' % 0
'%g' % 0
'%g' % 100000
'%g' % 1000000
'%g' % 1.5e-5
'%#g' % 1.0
'%.0e' % 12345
'a' < 'B'
'abc' < 'abd'
[1, 2] < [1, 2, 3]
(1, 'a') < (1, 'b')
[1] < ['a']
1 < 2.5
2.5 < 1
float('nan') < 1
float('nan') == float('nan')
[float('nan')] == [float('nan')]
1 == True
1.0 == True
'1' == 1
None < 1
[] == []
() == []
dict(a=1) == dict(a=1.0)
1 in [1.0]
'a' in ['a', 'b']
'' in 'abc'
3 in python.range(0, 10, 3)
4 in python.range(0, 10, 3)
[] is []
() is ()
'abc' is 'abc'
1 is 1
True is 1
None is not None
not []
[] or 0
[] and 0
1 and 2 and 3
0 or 0 or 'z'
'x' if [] else 'y'
'x' if [0] else 'y'
list(python.zip())
list(python.zip([1, 2, 3], [4, 5]))
list(python.enumerate([]))
python.sorted([])
python.sorted('cba')
python.sorted([3, 1.5, 2])
python.sorted([[2, 1], [1, 2]])
python.sorted([1, 'a'])
python.sorted(dict(b=1, a=2))
python.sorted([(1, 'b'), (1, 'a')])
python.sorted([-1, 3, -2], key=abs)
max(1, 2.0)
max(2.0, 2)
min(2, 2.0)
max([], default=5)
max(3, key=lambda x: x)
min('bca')
max([[1, 2], [1, 3]])
python.sum([1.5, 2])
python.sum([[1], [2]], [])
python.sum([], 0.0)
python.any([])
python.all([])
python.all('')
len(dict(a=1, b=2))
len(python.range(0, 10, 3))
len(python.range(10, 0))
len('héllo')
len([])
python.range(5)[-1]
python.range(5)[1:3]
python.range(0, 20, 2)[::-1]
python.range(-5)
list(python.range(-3, 3))
list(python.range(3, -3, -1))
python.tuple('ab')
list(dict(a=1, b=2))
list(dict(a=1).items())
dict(a=1).items()
dict(a=1).values()
list(python.reversed('abc'))
python.isinstance([], list)
python.isinstance(dict(), dict)
python.isinstance(1, float)
python.isinstance(1, bool)
python.isinstance(True, bool)
python.issubclass(bool, int)
python.issubclass(int, bool)
python.type('a')
python.type([]) == list
python.type(True) is bool
str
int
len
math.sqrt
python.type
python.range
'héllo'.upper()
'ß'.upper()
'HELLO wORLD'.swapcase()
"they're bill's".title()
'hello world'.capitalize()
'HELLO'.capitalize()
'  a b  '.split(' ')
' a  b '.split()
'a\tb\nc'.split()
'a,b,c'.split(',', 1)
'a,b,c'.rsplit(',')
' a b c '.rsplit(None, 1)
''.split()
''.split(',')
'abc'.split('')
'a b'.split(maxsplit=0)
'aXbXc'.replace('X', '')
'abc'.replace('', '-')
'abcabc'.find('c', 3)
'abcabc'.rfind('a', 0, 3)
'abcabc'.index('z')
'aaaa'.count('aa')
'abc'.count('')
'héllo'.find('l')
'abc'.startswith('bc', 1)
'abc'.endswith(('x', 'c'))
'abc'.startswith(1)
','.join('abc')
','.join([1, 2])
','.join(python.map(str, [1, 2]))
'   '.isspace()
''.isdigit()
'12a'.isalnum()
'abc'.islower()
'ABC1'.isupper()
'x'.center(4)
'x'.center(5, '-')
'ab'.center(5)
'abc'.zfill(2)
'+12'.zfill(5)
'a:b:c'.rpartition(':')
'abc'.partition('z')
'abc'.removeprefix('ab')
'abc'.removesuffix('x')
'a\nb\n'.splitlines()
'TeSt'.casefold()
(5).bit_length()
(2.0).is_integer()
(2.5).is_integer()
1.5.real
(3).real
True.real
[1, 2].count(1)
[1, 2, 1].index(1, 1)
(1, 2).index(3)
dict(a=1).get('a', 5)
dict(a=1).copy()
dict([(1, 2)])
dict([(1, 2, 3)])
dict(dict(a=1), b=2)
dict(a=1)['a']
dict(a=1)['b']
dict()[[]]
[1, 2, 3][-4]
[1, 2, 3][True]
'abc'[1.0]
[1, 2, 3][::-1][0]
[1, 2, 3, 4, 5][-2:-5:-1]
[1, 2, 3, 4, 5][10:-10:-1]
'abcdef'[-100:100]
'abcdef'[4:1]
[x for x in []]
[x + y for x, y in [(1, 2), (3, 4)]]
[x for x, in [(1,), (2,)]]
[(a, b) for a, b in dict(x=1).items()]
[x for x in 'abc' if x != 'b' if x != 'c']
[y for x in [[1, 2], [3]] for y in x]
[[y for y in python.range(x)] for x in python.range(3)]
[x for x in python.range(3)][-1]
list(x for x in 'ab')
python.tuple(x * 2 for x in [1, 2])
[a, b] = 1
[i for i in python.range(3) if i > 0][0]
(lambda x, y: x - y)(y=1, x=5)
(lambda x: lambda y: x + y)(1)(2)
[(lambda x: x * k)(2) for k in [1, 2]]
[f(1) for f in [lambda x: x + 1, lambda x: x * 10]]
python.sorted([3, 1, 2], key=lambda v: -v)
list(map(lambda v: v ** 2, python.range(4)))
list(python.filter(lambda v: v % 2, python.range(6)))
(lambda: undefined)()
(lambda x=1, y: x)(2)
(lambda x, x: x)(1, 1)
math.floor(float('inf'))
math.ceil(-0.5)
math.trunc(5)
math.sqrt(4)
math.sqrt(True)
math.sqrt('4')
math.exp(1000)
math.log(-1)
math.log(1, 1)
math.log(100, 10)
math.log(2.718281828459045)
math.log1p(-1)
math.acos(2)
math.atanh(1)
math.pow(0, -1)
math.pow(-8, 1/3)
math.pow(2, 0.5)
math.pow(10, 400)
math.fmod(5, 0)
math.fmod(5.5, float('inf'))
math.remainder(5, 2)
math.remainder(-5, 2)
math.remainder(6, 4)
math.copysign(1, -0.0)
math.frexp(0.1)
math.frexp(-3)
math.frexp(5e-324)
math.ldexp(1, 1024)
math.ldexp(1, -1075)
math.ldexp(3, -1074)
math.modf(-2.5)
math.modf(float('inf'))
math.hypot()
math.hypot(5)
math.hypot(-5)
math.hypot(3, 4, 12)
math.hypot(0.1, 0.2)
math.hypot(1e308, 1e308)
math.hypot(1e-310, 1e-310)
math.hypot(float('inf'), float('nan'))
math.hypot(2.5, 3.7, 8.1)
math.dist((1, 2), (4, 6))
math.dist([1.5], [0.2])
math.fsum([1e100, 1.0, -1e100, 1e-100])
math.fsum([0.1, 0.2, 0.3])
math.fsum([])
math.fsum([float('inf'), 1])
math.prod([])
math.prod([1.5, 2])
math.prod([2, 3], start=2)
math.isclose(1, 1.1, rel_tol=0.2)
math.isclose(0, 1e-10, abs_tol=1e-9)
math.gcd()
math.gcd(0, 0)
math.gcd(-4, 6)
math.lcm(4, 6)
math.lcm()
math.factorial(20)
math.factorial(2.0)
math.isqrt(0)
math.isqrt(99)
math.comb(10, 3)
math.comb(3, 5)
math.perm(5, 2)
math.perm(4)
math.nextafter(1, 2)
math.nextafter(0, -1)
math.ulp(1)
math.ulp(0)
math.exp2(10)
math.expm1(1e-10)
math.degrees(1)
math.radians(1)
math.tau / 2 == math.pi
math.inf > 1e308
math.e ** 2
sin(1)
cos(1)
tan(1)
asin(0.5)
acos(0.5)
atan(1)
sinh(1)
cosh(1)
tanh(0.5)
asinh(1)
acosh(2)
atanh(0.5)
log(10)
log10(2)
log2(10)
exp(0.5)
fabs(-0.0)
pow(2, 3)
floor(-0.0)
python.ord('é')
python.repr(1.0)
python.repr([1, 'a'])
python.repr('a\nb')
python.repr('a"b')
python.repr('a\'b"')
python.repr('\x00\x7f\xa0é')
python.repr('\u2028')
python.repr('\\')
str('\\')
'\101'
'\0'
'\q'
f'x'
1if 1else 2
1 if 1 else 2 if 0 else 3
not 1 == 2
-2 ** -2
2 ** -2 ** 2
3 - -3
3--3
+-+3
~-1
~True
-(-0.0)
1 < 2 == 2
1 == 1 in [True]
(1 < 2) < 3
'ab' 'cd' 'ef'
'a' "b"
"a'b"
'a"b'
[1, 2,]
(1, 2,)
[,]
(,)
1,
1, 2
(1)
((1,),)
[[]]
[()]
dict(a=[1, (2, 3)], b=dict(c=None))
{'a': 1, 'a': 2}
{1: 1, 1.0: 2, True: 3}
{(1, 2): 'x'}
{[1]: 2}
{'a': 1}.keys()
list({'b': 1, 'a': 2})
python.sorted({'b': 1, 'a': 2}.items())
{}.get(1)
{'x': {'y': 5}}['x']['y']
xacro.tokenize('a,b;c d')
xacro.tokenize('a,,b', skip_empty=False)
xacro.tokenize('a|b', '|')
xacro.message('hi')
xacro.warning('w')
xacro.dotify(dict(a=1)).a
xacro.dotify(dict(a=1)).b
xacro.dotify(dict(a=1))['a']
xacro.dotify(dict(a=1))
xacro.dotify(dict(a=dict(b=2))).a.b
xacro.fatal('x')
python.True
python.len([1])
python.foo
math.foo
xacro.foo
dotify(dict(a=1)).a
python.sorted([2, 1], reverse=1)
python.sorted(python.sorted)
list(5)
list(None)
list(dict(a=1).keys())
str(dict(a=1).keys())
int(True)
int('  0x1f  ', 16)
int('1e3')
int('12', base=8)
int(3.0, 2)
int('z', 36)
int('1', 1)
int(float('nan'))
int([1])
int()
float()
float('  -1_0.5 ')
float('1__0')
float('.')
float('infinity')
float('-iNF')
float('1e')
float(True)
float([1])
str()
str(-0.0)
str(1e100)
str(0.000123)
str(12345678901234567890.0)
bool()
bool(None)
bool(0.0)
bool(-0.0)
bool(float('nan'))
bool(dict())
bool(python.range(0))
bool(' ')
round(True)
round(1.5, None)
round(1, 2)
round('1')
round(float('inf'))
round(float('nan'), 2)
round(-0.0)
round(-0.4)
round(0.5000000000000001)
round(2**52 + 0.5)
round(1234.5678, 2)
round(-1234.5678, 1)
round(0.1 + 0.2, 16)
round(1e-320, 322)
round(1.5, -1)
round(55, -1)
round(65, -1)
round(-55, -1)
round(123, -5)
abs(True)
python.abs(-0.0)
python.abs('x')
python.set()
python.set([3, 1, 2])
python.set([3, 1, 2, 100, -1])
python.set([-1, -2, 2**61 - 1, 2**61, -2**61, 2**62 + 5, -(2**62) * 2])
python.set('abc')
python.set('hello world')
python.set('th ff mf rf lf'.split())
list(python.set('th ff mf rf lf'.split()) - python.set(['lf']))
', '.join(python.set('th ff mf rf lf'.split()) - python.set(['th']))
', '.join(python.set('E4 E3M5 E2M3 C6M2 G1M5'.split()))
python.set('hand_e hand_g hand_c'.split())
python.set([False, True])
python.set(['héllo', '日本', '😀x', 'abcdefghijklmnopq', ''])
python.set(range(20))
python.set(python.range(100, 0, -7))
python.set([i * 8 for i in python.range(30)])
python.set([i * 1024 for i in python.range(30)])
python.set(i * 37 % 101 for i in python.range(101))
python.set([1.5, 2.5, -0.5, 1e300, 0.1, 5e-324, float('inf'), -float('inf')])
python.set([(1, 2), (3, 4), ('a', 1.5), ()])
python.set([True, 1, 1.0, False, 0, 0.0])
python.set([python.frozenset([1, 2]), python.frozenset([3]), python.frozenset()])
python.set([1j, 2 + 3j, 1.5])
python.set(l)
python.set(t)
python.set(d)
python.set(python.set([5, 3]))
python.set(python.frozenset('xyz'))
python.frozenset([1, 2, 3])
python.frozenset()
python.frozenset('abc')
python.frozenset(python.frozenset([1]))
python.frozenset('abc') | python.set('cd')
python.set('abc') | python.frozenset('cd')
python.set([1, 2, 3]) & python.set([2, 3, 4])
python.set([1, 2, 3]) - python.set([2])
python.set([1, 2, 3]) ^ python.set([2, 3, 4])
python.set(range(50)) | python.set(range(25, 100, 2))
python.set(range(50)) - python.set(range(10, 40))
python.set(range(50)) ^ python.set(range(25, 75))
python.set(range(40)) & python.set(range(0, 200, 3))
python.set(range(10)) - python.set(range(100))
python.set(range(100)) - python.set([5])
python.set(range(30)) ^ python.set(range(15))
python.set(range(8)) ^ python.set(range(3, 5))
python.set(range(64)) - python.set(range(0, 64, 2)) - python.set(range(0, 64, 3))
python.set('abcdefghijklmnop') - python.set('aeiou')
python.set('abcdefghijklmnop') ^ python.set('ghijklmnopqrstuvwxyz')
python.set('abcdefghijklmnop') & python.set('ghijklmnopqrstuvwxyz')
python.set('abcdefghijklmnop') | python.set('ghijklmnopqrstuvwxyz')
python.frozenset('abc') - python.set('b')
python.frozenset('abc') & python.set('bcd')
python.frozenset('abc') ^ python.set('bcd')
python.set([1]) < python.set([1, 2])
python.set([1, 2]) <= python.set([1, 2])
python.set([1, 2]) < python.set([1, 2])
python.set([1, 2, 3]) > python.set([1])
python.set([1, 2]) >= python.set([3])
python.set([1, 2]) > python.set([1, 2])
python.set([1, 2]) == python.frozenset([2, 1])
python.set([1, 2]) != python.set([1])
python.set([1, 2]) == [1, 2]
python.set([1, 2, 3]) == python.set([3, 2, 1])
2 in python.set([1, 2])
'ff' in python.set('th ff'.split())
'x' not in python.set('th ff'.split())
[1] in python.set([1])
python.set([1]) in python.set([python.frozenset([1])])
python.set([[1]])
python.set(1)
python.set([1], [2])
python.set([1, 2]) | [3]
python.set([1]) + python.set([2])
python.set([1]) < [1]
python.set([1]) * 2
len(python.set('hello'))
python.sorted(python.set('hello'))
python.sorted([python.set([1, 2]), python.set([1])])
[x for x in python.set('cab')]
min(python.set([3, 1, 2]))
max(python.set('hello'))
python.sum(python.set([1, 2, 3]))
python.any(python.set([0, '']))
python.all(python.set([1, 'a']))
list(python.enumerate(python.set('ab')))
list(python.zip(python.set('ab'), python.set([1, 2])))
bool(python.set())
bool(python.frozenset([0]))
str(python.set())
repr(python.frozenset([1]))
str([python.set([1]), python.frozenset()])
str({python.frozenset([1]): 2})
python.dict([(python.frozenset([1]), 'x')])[python.frozenset([1])]
python.type(python.set())
python.type(python.frozenset())
python.isinstance(python.set(), python.set)
python.isinstance(python.frozenset(), python.set)
python.isinstance(python.frozenset(), python.frozenset)
python.set('abc').union('cde', [1, 2])
python.set('abc').union()
python.set('abc').intersection('bcd', 'cde')
python.set('abc').intersection()
python.set(range(20)).intersection(range(5, 100))
python.set('abcdef').difference('ab', 'ef')
python.set(range(100)).difference([5, 6])
python.set('abcd').difference(d)
python.set('jkl').intersection(d)
python.set(range(10)).symmetric_difference(range(5, 15))
python.set('ab').symmetric_difference(d)
python.set([1, 2]).issubset([1, 2, 3])
python.set([1, 2]).issuperset(range(2))
python.set([1, 2]).isdisjoint([3])
python.set([1, 2]).isdisjoint(python.set([2]))
python.frozenset([1]).copy()
python.set([1]).copy()
python.set([1]).union(1)
python.set([1]).issubset(1)
python.frozenset([1]).add
python.hash(python.frozenset([1, 2, 3]))
python.hash(python.frozenset('abc'))
python.hash(python.frozenset())
python.hash(python.frozenset(range(100)))
python.hash(1)
python.hash(-1)
python.hash(2**61 - 1)
python.hash(2**62)
python.hash(-(2**62) * 2)
python.hash(1.5)
python.hash(-0.5)
python.hash(1e300)
python.hash(0.1)
python.hash(1e-300)
python.hash(5e-324)
python.hash(2.0)
python.hash(-1.0)
python.hash(float('inf'))
python.hash(-float('inf'))
python.hash('a')
python.hash('')
python.hash('hand_e')
python.hash('héllo')
python.hash('日本')
python.hash('😀x')
python.hash('abcdefghijklmnopq')
python.hash((1, 'a', 2.5))
python.hash(())
python.hash(((1, 2), (3,)))
python.hash(True)
python.hash(python.range(5))
python.hash(python.range(2, 20, 3))
python.hash(1j)
python.hash(python.complex(1.5, -2))
python.hash([1])
python.hash(python.set())
python.hash(d)
python.hash(math)
python.set([python])
python.hash(python.slice(1))
python.hash(1, 2)
{1, 2, 3}
{3, 'a', (1, 2)}
{x * 2 for x in python.range(10)}
{c for c in 'mississippi' if c != 's'}
1j
2.5J
1 + 2j
(1 + 2j) * (3 - 4j)
(1 + 2j) / (3 - 4j)
(1 + 2j) - 1
2 * (1 + 2j)
1 / (1 + 2j)
(1 + 2j) ** 2
(1 + 2j) ** -2
(1 + 2j) ** 0.5
(1 + 2j) ** (1 + 1j)
(1 + 2j) ** 0
0j ** 0
2 ** 1j
(-8) ** (1 / 3)
(-1) ** 0.5
(-2.0) ** 1.5
(-2) ** 2.0
(1 + 1j) ** 1000
python.complex('inf') ** 2
python.abs(3 + 4j)
python.abs(python.complex('inf'))
python.abs(python.complex(1e308, 1e308))
-(1 + 2j)
+(1 + 2j)
~(1 + 2j)
(1j).real
(1j).imag
(1 + 2j).conjugate()
python.complex()
python.complex(1)
python.complex(1, 2)
python.complex(1.5, -2.5)
python.complex('1+2j')
python.complex(' (1.5-2.5J) ')
python.complex('j')
python.complex('-j')
python.complex('1+j')
python.complex('1-J')
python.complex('1e3+1e-3j')
python.complex('inf+nanj')
python.complex('-1.5')
python.complex('1+')
python.complex('1 + 2j')
python.complex('')
python.complex('1+2')
python.complex(1j, 1j)
python.complex(1 + 2j, 3)
python.complex('1', 2)
python.complex([1])
python.complex(1, 'a')
python.complex(real=1, imag=2)
python.complex(imag=2)
python.complex(True)
python.complex(-0.0, 0)
python.complex(0, -0.0)
python.complex(-0.0, -0.0)
python.complex(1e16, 1e-5)
python.complex(float('nan'), float('inf'))
python.complex(1e300, 123456789.0)
1j == 1j
1 + 0j == 1
(1 + 0j) == 1.0
1j == 1
1j < 2j
(1 + 2j) // 1
1j % 2
python.divmod(1j, 2)
1 / 0j
(1 + 1j) / 0
0j ** -1
0j ** 1j
float(1j)
int(1j)
math.sqrt(1j)
round(1j)
str(1j + 1)
str([1j, 2 - 0j])
'%s' % (1 + 1j)
'{}'.format(2j)
bool(0j)
bool(1j)
python.type(1j)
python.isinstance(1j, python.complex)
1e308j * 10
'{:.3f}'.format(1 + 2j)
'{}'.format(-1.5j)
'{:>20}'.format(1 + 2j)
'{:e}'.format(1 - 2j)
'{:+g}'.format(2j)
'{: .2}'.format(-1 + 2j)
'{:010}'.format(1j)
'{:=10}'.format(1j)
'{:d}'.format(1j)
'{:<14.1f}|'.format(-0.0 + 1j)
'{:n}'.format(1.5 + 2j)
'{:^16.3}'.format(python.complex(1e20, -1e-20))
python.slice(3)
python.slice(1, 5)
python.slice(1, 5, 2)
python.slice(None)
python.slice('a', [1], 2.5)
l[python.slice(1, None)]
'hello'[python.slice(None, None, -1)]
t[python.slice(1)]
python.range(10)[python.slice(2, 8, 3)]
python.slice(1, 2).start
python.slice(1, 2).stop
python.slice(1, 2).step
python.slice(1, 10, 2).indices(5)
python.slice(None, None, -1).indices(4)
python.slice(-100, 100).indices(10)
python.slice(1, 2, 0).indices(3)
python.slice(1).indices(-1)
python.slice(1, 2) == python.slice(1, 2)
python.slice(1, 2) == python.slice(1, 3)
python.slice(1, 2) < python.slice(1, 3)
l[python.slice('a')]
l[python.slice(0, 2, 0)]
d[python.slice(1)]
python.slice(1, 2, 3, 4)
python.slice()
python.type(python.slice(1))
python.vars(python)
python.vars(math)
python.vars(xacro)
python.vars(1)
python.vars(l)
python.vars(d)
python.vars(python.len)
python.vars(xacro.dotify(d))
python.vars(lambda: 1)
python.vars(1, 2)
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
    # The order of a set of strings follows str hashes, which CPython
    # randomizes per process unless PYTHONHASHSEED is set; capstan matches
    # PYTHONHASHSEED=0, so the oracle runs with it.
    if os.environ.get("PYTHONHASHSEED") != "0":
        os.environ["PYTHONHASHSEED"] = "0"
        os.execv(sys.executable, [sys.executable] + sys.argv)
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
