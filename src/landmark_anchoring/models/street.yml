%YAML:1.0
---
name: Street
feature_class: Color
definite: 0
appearance: street
recognise: 0
hue_bins: 30
hue_sat_min: 60
hue_val_min: 40
image: "street.png"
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
   data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0. ]
