decoder:
  product: lunchbox
  num_classes: 6
  architecture: crop
  diameter_m: 0.24642
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [12, 24, 48, 96, 192]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
  half_turn_axis: [0.0, 1.0, 0.0]
train:
  batch: 8
  lr: 0.001
  weight_decay: 1.0e-05
  optimizer: adamw
  momentum: 0.9
  ce_weight: 0.1
  bf16: true
  seed: 0
  eval_every_s: 600.0
  checkpoint_every_s: 120.0
  eval_poses: 48
  lr_schedule: cosine
  lr_final: 5.0e-05
  workers: 1
  finest_batch: 0
  grow_at: [0.5, 0.75]
  class_balance: 0.5
  class_weights: [1.0, 0.5064, 1.5422, 1.0, 1.2847, 0.5152]
step: 37489
train_time_s: 3549.8
commands: [c2f_train_decoder --product lunchbox --out runs/s30/lunchbox_balance --crop-top-px 192 --batch
    8 --grow-at 0.5 0.75 --class-balance 0.5 --budget-min 60 --seed 0 --threads 2 --workers 1 --eval-every-s
    600]
history:
- step: 7493
  train_time_s: 599.3
  eval:
  - {level_px: 20, silhouette_iou: 0.9695863746958637, face_iou: 0.8623606285689723}
  - {level_px: 40, silhouette_iou: 0.9665314401622718, face_iou: 0.8524460459518508}
  - {level_px: 80, silhouette_iou: 0.0, face_iou: 0.0}
  - {level_px: 160, silhouette_iou: 0.0, face_iou: 0.0}
  - {level_px: 320, silhouette_iou: 0.0, face_iou: 0.0}
- step: 15836
  train_time_s: 1198.3
  eval:
  - {level_px: 20, silhouette_iou: 0.9709117575164996, face_iou: 0.8740551776497065}
  - {level_px: 40, silhouette_iou: 0.97621907278405, face_iou: 0.8808974372689837}
  - {level_px: 80, silhouette_iou: 0.0, face_iou: 0.0}
  - {level_px: 160, silhouette_iou: 0.0, face_iou: 0.0}
  - {level_px: 320, silhouette_iou: 0.0, face_iou: 0.0}
- step: 25099
  train_time_s: 1797.5
  eval:
  - {level_px: 20, silhouette_iou: 0.9776427703523694, face_iou: 0.9102279223174874}
  - {level_px: 40, silhouette_iou: 0.9823279218834242, face_iou: 0.9141381787609145}
  - {level_px: 80, silhouette_iou: 0.980128797591008, face_iou: 0.9139283025055498}
  - {level_px: 160, silhouette_iou: 0.9800706413609639, face_iou: 0.9094173406234983}
  - {level_px: 320, silhouette_iou: 0.12781766584797852, face_iou: 0.0}
- step: 29837
  train_time_s: 2396.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9802439024390244, face_iou: 0.924056245114967}
  - {level_px: 40, silhouette_iou: 0.9894179894179894, face_iou: 0.9447898813422813}
  - {level_px: 80, silhouette_iou: 0.9891343444637611, face_iou: 0.9465094282229265}
  - {level_px: 160, silhouette_iou: 0.9883063263373423, face_iou: 0.9418252160093195}
  - {level_px: 320, silhouette_iou: 0.0, face_iou: 0.0}
- step: 34087
  train_time_s: 2996.0
  eval:
  - {level_px: 20, silhouette_iou: 0.985812133072407, face_iou: 0.9436601319785487}
  - {level_px: 40, silhouette_iou: 0.9910886319845857, face_iou: 0.958899859755493}
  - {level_px: 80, silhouette_iou: 0.9919120074427539, face_iou: 0.9651082779780215}
  - {level_px: 160, silhouette_iou: 0.9909618576904774, face_iou: 0.9595458785562304}
  - {level_px: 320, silhouette_iou: 0.991767372025935, face_iou: 0.9634073704942218}
- step: 37489
  train_time_s: 3549.8
  eval:
  - {level_px: 20, silhouette_iou: 0.984355903202151, face_iou: 0.9407641846648105}
  - {level_px: 40, silhouette_iou: 0.990909090909091, face_iou: 0.9596509202599103}
  - {level_px: 80, silhouette_iou: 0.9925506510670892, face_iou: 0.96462744662189}
  - {level_px: 160, silhouette_iou: 0.991345497633886, face_iou: 0.9594189511114873}
  - {level_px: 320, silhouette_iou: 0.9922766567363415, face_iou: 0.9643084214083935}
