```python
rw.place_object(t1)
```
