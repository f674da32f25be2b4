*KEYWORD
$ The same block in comma-separated free format; element 2 uses the two-card layout.
*NODE
1, 0, 0, 0
2, 1, 0, 0
3, 2, 0, 0
4, 0, 1, 0
5, 1, 1, 0
6, 2, 1, 0
7, 0, 0, 1
8, 1, 0, 1
9, 2, 0, 1
10, 0, 1, 1
11, 1, 1, 1
12, 2, 1, 1
*ELEMENT_SOLID
1, 1, 1, 2, 5, 4, 7, 8, 11, 10
2, 1
2, 3, 6, 5, 8, 9, 12, 11
*END
