name: cupsoup
description: 'Cup soup: tapered cup 68/90 mm x 80 mm, foil lid with a printed tab mark, label and back
  panel.'
units: metres
frame: origin at the bounding-box centre
classes:
- id: 1
  name: lid
  color: [240, 210, 40]
  appearance: foil
- id: 2
  name: bottom
  color: [40, 180, 60]
  appearance: paper
- id: 3
  name: label
  color: [230, 40, 40]
  appearance: label
- id: 4
  name: side
  color: [40, 80, 230]
  appearance: paper
- id: 5
  name: back_panel
  color: [40, 200, 210]
  appearance: label
- id: 6
  name: lid_mark
  color: [245, 140, 30]
  appearance: label
front_class: 3
symmetries: []
resting_classes: [2, 1]
display_class: 2
min_silhouette_iou: 0.84
segmenter_turns: true
dimensions_m: [0.093911, 0.083, 0.093911]
suction:
  graspable_classes: [1, 2, 3, 4, 5, 6]
  edge_margin_m: 0.01
  mass_kg: 0.04
