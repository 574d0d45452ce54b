# Small in memory (the lists share their items), 10**8 comparisons for ==.
a = [[[[0] * 100] * 100] * 100] * 100
b = [[[[0] * 100] * 100] * 100] * 100
print(a == b)
