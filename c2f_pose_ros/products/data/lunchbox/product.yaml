name: lunchbox
description: Lunchbox (bento) with lid, 196 x 55 x 146 mm overall; 2-fold symmetric about +y.
units: metres
frame: origin at the bounding-box centre
classes:
- id: 1
  name: lid
  color: [230, 40, 40]
  appearance: label
- id: 2
  name: lid_rim
  color: [240, 210, 40]
  appearance: plastic
- id: 3
  name: long_side
  color: [40, 80, 230]
  appearance: film
- id: 4
  name: short_side
  color: [40, 200, 210]
  appearance: film
- id: 5
  name: bottom
  color: [40, 180, 60]
  appearance: plastic
front_class: 1
symmetries:
- kind: discrete
  axis: [0.0, 1.0, 0.0]
  angle_deg: 180.0
resting_classes: [5, 1, 3]
display_class: 5
dimensions_m: [0.196, 0.055, 0.146]
suction:
  graspable_classes: [1, 3, 5]
  edge_margin_m: 0.015
  mass_kg: 0.45
