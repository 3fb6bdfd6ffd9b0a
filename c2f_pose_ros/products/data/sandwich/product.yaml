name: sandwich
description: Triangular sandwich pack (CSP-like), 170 x 85 x 62 mm, film flap on the ridge.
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
- id: 6
  name: flap
  color: [240, 210, 40]
  appearance: plastic
front_class: 1
symmetries: []
resting_classes: [1, 2, 3, 4, 5]
display_class: 3
min_silhouette_iou: 0.86
segmenter_turns: true
dimensions_m: [0.17, 0.099, 0.062]
suction:
  graspable_classes: [1, 2, 3, 4, 5]
  edge_margin_m: 0.012
  mass_kg: 0.18
