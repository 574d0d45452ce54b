a = []
a.append(a)
print(a, a == a)
b = []
c = []
for i in range(200):
    b = [b]
    c = [c]
print(b == c)
