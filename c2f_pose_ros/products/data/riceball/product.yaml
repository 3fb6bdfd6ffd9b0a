name: riceball
description: Triangular rice ball (onigiri) in film, 100 x 92 x 36 mm with 16 mm corner radius.
units: metres
frame: origin at the bounding-box centre
classes:
- id: 1
  name: front
  color: [230, 40, 40]
  appearance: label
- id: 2
  name: back
  color: [40, 80, 230]
  appearance: film
- id: 3
  name: bottom
  color: [40, 180, 60]
  appearance: film
- id: 4
  name: left
  color: [40, 200, 210]
  appearance: film
- id: 5
  name: right
  color: [200, 50, 200]
  appearance: film
front_class: 1
symmetries: []
resting_classes: [1, 2, 3]
display_class: 3
min_silhouette_iou: 0.9
segmenter_turns: true
dimensions_m: [0.1, 0.092, 0.036]
suction:
  graspable_classes: [1, 2]
  edge_margin_m: 0.012
  mass_kg: 0.11
