decoder:
  product: riceball
  num_classes: 6
  architecture: crop
  diameter_m: 0.106396
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [8, 16, 32, 64, 128]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.001, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 7492
train_time_s: 2860.3
commands: [c2f_train_decoder --product riceball --out runs/s17/riceball_crop --budget-min 48 --seed 0
    --threads 1 --eval-every-s 600]
history:
- step: 1436
  train_time_s: 599.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9386317907444668, face_iou: 0.8486696696696697}
  - {level_px: 40, silhouette_iou: 0.947998046875, face_iou: 0.8568458776449175}
  - {level_px: 80, silhouette_iou: 0.9403400496157802, face_iou: 0.845986816950866}
  - {level_px: 160, silhouette_iou: 0.9436331377098404, face_iou: 0.848578597182496}
  - {level_px: 320, silhouette_iou: 0.9440847269512218, face_iou: 0.8418040949164393}
- step: 2713
  train_time_s: 1199.4
  eval:
  - {level_px: 20, silhouette_iou: 0.9651282051282051, face_iou: 0.9230768628407402}
  - {level_px: 40, silhouette_iou: 0.9620315581854043, face_iou: 0.9075158343733285}
  - {level_px: 80, silhouette_iou: 0.9625470475720368, face_iou: 0.9049723132714347}
  - {level_px: 160, silhouette_iou: 0.9618009026077046, face_iou: 0.9004341951674928}
  - {level_px: 320, silhouette_iou: 0.960204935413252, face_iou: 0.9018088101227211}
- step: 4372
  train_time_s: 1799.0
  eval:
  - {level_px: 20, silhouette_iou: 0.9672466734902764, face_iou: 0.9164008139383956}
  - {level_px: 40, silhouette_iou: 0.9688118811881188, face_iou: 0.9280153696850446}
  - {level_px: 80, silhouette_iou: 0.9693498452012383, face_iou: 0.9276700789310336}
  - {level_px: 160, silhouette_iou: 0.9699873076804012, face_iou: 0.9259617296938064}
  - {level_px: 320, silhouette_iou: 0.9692565893824818, face_iou: 0.9270989304579338}
- step: 6183
  train_time_s: 2398.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9672466734902764, face_iou: 0.9133457336282401}
  - {level_px: 40, silhouette_iou: 0.973807758833704, face_iou: 0.9423776211186166}
  - {level_px: 80, silhouette_iou: 0.9745270186719426, face_iou: 0.9485308506459876}
  - {level_px: 160, silhouette_iou: 0.9748245912280159, face_iou: 0.9456926890599672}
  - {level_px: 320, silhouette_iou: 0.9780968044390477, face_iou: 0.9518109768038953}
- step: 7492
  train_time_s: 2860.3
  eval:
  - {level_px: 20, silhouette_iou: 0.9722792607802875, face_iou: 0.9303544870579843}
  - {level_px: 40, silhouette_iou: 0.9757425742574257, face_iou: 0.947613653493231}
  - {level_px: 80, silhouette_iou: 0.9745427582797825, face_iou: 0.9500113156207688}
  - {level_px: 160, silhouette_iou: 0.975769290242771, face_iou: 0.9488193850783093}
  - {level_px: 320, silhouette_iou: 0.9789534369775352, face_iou: 0.9535111462684774}
