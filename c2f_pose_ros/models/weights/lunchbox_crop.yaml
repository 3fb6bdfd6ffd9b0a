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
train: {batch: 16, lr: 0.001, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 5803
train_time_s: 3535.2
commands: [c2f_train_decoder --product lunchbox --out runs/s22/lunchbox_crop192 --crop-top-px 192 --budget-min
    60 --seed 0 --threads 2 --eval-every-s 600]
history:
- step: 1009
  train_time_s: 599.5
  eval:
  - {level_px: 20, silhouette_iou: 0.9390359168241966, face_iou: 0.7667727005691686}
  - {level_px: 40, silhouette_iou: 0.942346968547587, face_iou: 0.7410600838859439}
  - {level_px: 80, silhouette_iou: 0.9390024648397854, face_iou: 0.7391568191606478}
  - {level_px: 160, silhouette_iou: 0.9393380354178597, face_iou: 0.7377737855357556}
  - {level_px: 320, silhouette_iou: 0.938435092115173, face_iou: 0.7325666079994327}
- step: 2005
  train_time_s: 1198.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9631067961165048, face_iou: 0.8419708127575246}
  - {level_px: 40, silhouette_iou: 0.9607257968246389, face_iou: 0.8448902610302345}
  - {level_px: 80, silhouette_iou: 0.9624448045672827, face_iou: 0.8409986924957578}
  - {level_px: 160, silhouette_iou: 0.9627023432246368, face_iou: 0.8419833921493509}
  - {level_px: 320, silhouette_iou: 0.9626424392890858, face_iou: 0.8391780782980487}
- step: 2913
  train_time_s: 1798.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9717624148003895, face_iou: 0.8513709410950299}
  - {level_px: 40, silhouette_iou: 0.9729389929952703, face_iou: 0.871597891222301}
  - {level_px: 80, silhouette_iou: 0.9740234549849304, face_iou: 0.8725111193104313}
  - {level_px: 160, silhouette_iou: 0.9731170370591261, face_iou: 0.870264236729205}
  - {level_px: 320, silhouette_iou: 0.9738163584849389, face_iou: 0.8679103388081455}
- step: 3922
  train_time_s: 2398.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9788269651983451, face_iou: 0.8932763685069643}
  - {level_px: 40, silhouette_iou: 0.9824971527902655, face_iou: 0.9153436216234054}
  - {level_px: 80, silhouette_iou: 0.9820911560158792, face_iou: 0.9174822433345506}
  - {level_px: 160, silhouette_iou: 0.9820806575522291, face_iou: 0.9152713359469786}
  - {level_px: 320, silhouette_iou: 0.9827447530124918, face_iou: 0.9157903059344713}
- step: 4914
  train_time_s: 2998.4
  eval:
  - {level_px: 20, silhouette_iou: 0.9802679658952497, face_iou: 0.9055090591201702}
  - {level_px: 40, silhouette_iou: 0.98612195854611, face_iou: 0.9372699757179281}
  - {level_px: 80, silhouette_iou: 0.9876885287642099, face_iou: 0.9411966861313079}
  - {level_px: 160, silhouette_iou: 0.9869607025131983, face_iou: 0.9373693340534132}
  - {level_px: 320, silhouette_iou: 0.9879312989379094, face_iou: 0.940438389312933}
- step: 5803
  train_time_s: 3535.2
  eval:
  - {level_px: 20, silhouette_iou: 0.983402489626556, face_iou: 0.9251282924740328}
  - {level_px: 40, silhouette_iou: 0.987081655951451, face_iou: 0.9450863901423172}
  - {level_px: 80, silhouette_iou: 0.9894107779408681, face_iou: 0.9531321610592449}
  - {level_px: 160, silhouette_iou: 0.9882829159527425, face_iou: 0.9484865731772032}
  - {level_px: 320, silhouette_iou: 0.9894024920789894, face_iou: 0.9523247526111961}
