# A fuzz finding: repeating an empty list 10**18 times used to loop 10**18 times.
x = [] * 100 ** 9
print(len(x))
