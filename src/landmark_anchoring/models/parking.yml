%YAML:1.0
---
name: Parking
feature_class: Color
definite: 1
appearance: parking
recognise: 1
hue_bins: 30
hue_sat_min: 60
hue_val_min: 40
image: "parking.png"
hue_centre: 108
hue_tolerance: 6
sat_min: 121
val_min: 58
size_m: !!opencv-matrix
   rows: 1
   cols: 2
   dt: d
   data: [ 9.0000000000000002e-01, 9.0000000000000002e-01 ]
on_ground: 1
hue_histogram: !!opencv-matrix
   rows: 1
   cols: 30
   dt: f
   data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 1.85532208e-05, 2.50018567e-01, 4.99981433e-01,
       2.49981448e-01, 0., 0., 0., 0., 0., 0., 0., 0., 0., 0. ]
