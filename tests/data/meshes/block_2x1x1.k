*KEYWORD
$ Two unit hexahedra side by side (2 x 1 x 1 m), standard fixed-width format.
*NODE
$#   nid               x               y               z      tc      rc
       1        0.000000        0.000000        0.000000       0       0
       2        1.000000        0.000000        0.000000       0       0
       3        2.000000        0.000000        0.000000       0       0
       4        0.000000        1.000000        0.000000       0       0
       5        1.000000        1.000000        0.000000       0       0
       6        2.000000        1.000000        0.000000       0       0
       7        0.000000        0.000000        1.000000       0       0
       8        1.000000        0.000000        1.000000       0       0
       9        2.000000        0.000000        1.000000       0       0
      10        0.000000        1.000000        1.000000       0       0
      11        1.000000        1.000000        1.000000       0       0
      12        2.000000        1.000000        1.000000       0       0
*NODE
$ a node no solid uses: dropped
      99        5.000000        5.000000        5.000000
*PART
$# title
block
$#     pid     secid       mid
         1         1         1
*ELEMENT_SHELL
$ lower-dimensional: skipped
       1       2       1       2       5       4
*ELEMENT_SOLID
$#   eid     pid      n1      n2      n3      n4      n5      n6      n7      n8
       1       1       1       2       5       4       7       8      11      10
       2       1       2       3       6       5       8       9      12      11
*END
