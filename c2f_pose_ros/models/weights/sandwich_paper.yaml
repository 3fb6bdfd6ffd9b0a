decoder:
  product: sandwich
  num_classes: 7
  architecture: paper
  diameter_m: 0.180953
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [12, 24, 48, 96, 192]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.001, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 405
train_time_s: 3423.1
commands: [c2f_train_decoder --product sandwich --architecture paper --out runs/s22/sandwich_paper --budget-min
    60 --seed 0 --threads 1 --eval-every-s 600]
history:
- step: 69
  train_time_s: 603.9
  eval:
  - {level_px: 20, silhouette_iou: 0.28441479684657367, face_iou: 0.030949105914718018}
  - {level_px: 40, silhouette_iou: 0.005342695771637918, face_iou: 0.001922207146087743}
  - {level_px: 80, silhouette_iou: 0.2380038387715931, face_iou: 0.0506602139440949}
  - {level_px: 160, silhouette_iou: 0.0011009661927450125, face_iou: 0.001070683576083144}
  - {level_px: 320, silhouette_iou: 0.0, face_iou: 0.0}
- step: 144
  train_time_s: 1207.5
  eval:
  - {level_px: 20, silhouette_iou: 0.5561735261401557, face_iou: 0.2322839472755764}
  - {level_px: 40, silhouette_iou: 0.5476896990250106, face_iou: 0.23409835065522677}
  - {level_px: 80, silhouette_iou: 0.5571299889135255, face_iou: 0.2142674985400895}
  - {level_px: 160, silhouette_iou: 0.4291726985148249, face_iou: 0.1611723853783533}
  - {level_px: 320, silhouette_iou: 0.2781512471040624, face_iou: 0.06960931712871589}
- step: 218
  train_time_s: 1813.0
  eval:
  - {level_px: 20, silhouette_iou: 0.5998868138087153, face_iou: 0.31598650268310086}
  - {level_px: 40, silhouette_iou: 0.6009057458250778, face_iou: 0.33235393586456285}
  - {level_px: 80, silhouette_iou: 0.6062825750105648, face_iou: 0.3125070164027787}
  - {level_px: 160, silhouette_iou: 0.5917763157894737, face_iou: 0.2819422691589112}
  - {level_px: 320, silhouette_iou: 0.5359420131887296, face_iou: 0.21141147077879918}
- step: 283
  train_time_s: 2419.0
  eval:
  - {level_px: 20, silhouette_iou: 0.610073571024335, face_iou: 0.33481024698706596}
  - {level_px: 40, silhouette_iou: 0.6280598685130787, face_iou: 0.37969964170452997}
  - {level_px: 80, silhouette_iou: 0.6126288295919808, face_iou: 0.3531283440923141}
  - {level_px: 160, silhouette_iou: 0.595034017249692, face_iou: 0.3379169651492972}
  - {level_px: 320, silhouette_iou: 0.5329451425068955, face_iou: 0.2517715365617647}
- step: 357
  train_time_s: 3024.3
  eval:
  - {level_px: 20, silhouette_iou: 0.6234357224118316, face_iou: 0.369841095884662}
  - {level_px: 40, silhouette_iou: 0.6356229807557241, face_iou: 0.42765492908852143}
  - {level_px: 80, silhouette_iou: 0.6343420126671359, face_iou: 0.4292698370207702}
  - {level_px: 160, silhouette_iou: 0.6309204329358239, face_iou: 0.419252602934091}
  - {level_px: 320, silhouette_iou: 0.606780633624256, face_iou: 0.3266600628633218}
- step: 405
  train_time_s: 3423.1
  eval:
  - {level_px: 20, silhouette_iou: 0.6397727272727273, face_iou: 0.3818147883824059}
  - {level_px: 40, silhouette_iou: 0.6475548060708263, face_iou: 0.43999333061074924}
  - {level_px: 80, silhouette_iou: 0.6491886018716484, face_iou: 0.44329276417144725}
  - {level_px: 160, silhouette_iou: 0.6486939108244134, face_iou: 0.43861767905272914}
  - {level_px: 320, silhouette_iou: 0.6175979097085359, face_iou: 0.338420481909017}
