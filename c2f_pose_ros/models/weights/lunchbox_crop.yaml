decoder:
  product: lunchbox
  num_classes: 6
  architecture: crop
  diameter_m: 0.24642
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [16, 32, 64, 128, 256]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [144, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.001, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 330.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05}
step: 633
train_time_s: 1275.8
commands: [c2f_train_decoder --product lunchbox --out /work/main/runs/lunchbox_crop --budget-min 22 --eval-every-s
    330]
history:
- step: 179
  train_time_s: 331.2
  eval:
  - {level_px: 20, silhouette_iou: 0.8846584546472565, face_iou: 0.4154962980410926}
  - {level_px: 40, silhouette_iou: 0.8780959752321982, face_iou: 0.4113045969700052}
  - {level_px: 80, silhouette_iou: 0.8730246896436804, face_iou: 0.4099963887728079}
  - {level_px: 160, silhouette_iou: 0.8699864788421474, face_iou: 0.3470005154556889}
  - {level_px: 320, silhouette_iou: 0.869147751870864, face_iou: 0.34773901731919943}
- step: 326
  train_time_s: 663.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9225208945109555, face_iou: 0.5395645788083284}
  - {level_px: 40, silhouette_iou: 0.9274405594405595, face_iou: 0.5199302950426272}
  - {level_px: 80, silhouette_iou: 0.9268889354861257, face_iou: 0.5048354713559997}
  - {level_px: 160, silhouette_iou: 0.9263888743368642, face_iou: 0.499293698362029}
  - {level_px: 320, silhouette_iou: 0.9255131327187337, face_iou: 0.4966302985662493}
- step: 462
  train_time_s: 994.2
  eval:
  - {level_px: 20, silhouette_iou: 0.9448244414044688, face_iou: 0.67840515150478}
  - {level_px: 40, silhouette_iou: 0.9452817455854234, face_iou: 0.6646160684780507}
  - {level_px: 80, silhouette_iou: 0.9441664914862308, face_iou: 0.6556333141854963}
  - {level_px: 160, silhouette_iou: 0.944552143841211, face_iou: 0.6527871658838214}
  - {level_px: 320, silhouette_iou: 0.9445341930571249, face_iou: 0.6507493834598148}
