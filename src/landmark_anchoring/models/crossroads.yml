%YAML:1.0
---
name: CrossRoads
feature_class: Color
definite: 0
appearance: crossroads
recognise: 1
hue_bins: 30
hue_sat_min: 60
hue_val_min: 40
image: "crossroads.png"
hue_centre: 88
hue_tolerance: 7
sat_min: 116
val_min: 56
size_m: !!opencv-matrix
   rows: 1
   cols: 2
   dt: d
   data: [ 8.0000000000000004e-01, 8.0000000000000004e-01 ]
on_ground: 1
hue_histogram: !!opencv-matrix
   rows: 1
   cols: 30
   dt: f
   data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       2.50000000e-01, 5.00000000e-01, 2.50000000e-01, 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0. ]
