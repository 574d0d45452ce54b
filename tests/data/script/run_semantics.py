# Python semantics the subset keeps (no robot moves).
a = [1, 2, 3]
b = a
b.append(4)
c = a.copy()
c.append(5)
assert_ok = len(a) == 4 and len(c) == 5 and a[-1] == 4
print(assert_ok, -7 // 2, -7 % 2, 7 % -2, a[1:3], a[::-1], "abc"[-1])
x, (y, z) = 1, (2, 3)
print(x + y + z, [1, 2] == [1, 2], (1,) + (2,), {"k": [1]}["k"][0], round(2.5), round(0.125, 2))
s = 0
for i in range(10):
    if i % 2 == 0:
        continue
    s += i
print(s, min(3, 1, 2), max([4, 9, 1]), abs(-2.5), f"{s} items", 0.1 + 0.2, 1e16, 2 ** 10)
