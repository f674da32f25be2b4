*KEYWORD
*TITLE
one steel hexahedron on a wall, spinning
*CONTROL_TERMINATION
     0.006
*CONTROL_TIMESTEP
       0.0       0.9
*DATABASE_BINARY_D3PLOT
     0.001
*PART
block
         1         1         1         0         1
*SECTION_SOLID
         1         2
*HOURGLASS
         1         4      0.05
*MAT_PLASTIC_KINEMATIC
         1    7.8e-6     210.0      0.33       1.0       0.1       1.0
      40.4       5.0
*NODE
       1            0.0            0.0            1.0
       2            1.0            0.0            1.0
       3            1.0            1.0            1.0
       4            0.0            1.0            1.0
       5            0.0            0.0            2.0
       6            1.0            0.0            2.0
       7            1.0            1.0            2.0
       8            0.0            1.0            2.0
*ELEMENT_SOLID
       1       1
       1       2       3       4       5       6       7       8
*SET_NODE_LIST
         1
         5         6         7         8
*BOUNDARY_SPC_SET
         1         0         0         0         1
*INITIAL_VELOCITY_GENERATION
         1         2     100.0       0.0       0.0    -100.0
       0.5       0.5       0.0       0.0       0.0       1.0
*RIGIDWALL_PLANAR
         0
       0.0       0.0       0.0       0.0       0.0       1.0       0.1
*END
