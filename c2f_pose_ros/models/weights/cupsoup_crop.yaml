decoder:
  product: cupsoup
  num_classes: 5
  architecture: crop
  diameter_m: 0.115974
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [8, 16, 32, 64, 128]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.001, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05}
step: 3004
train_time_s: 1469.5
commands: [c2f_train_decoder --product cupsoup --out /work/main/runs/cupsoup_crop --budget-min 25 --eval-every-s
    300]
history:
- step: 466
  train_time_s: 299.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9500402900886382, face_iou: 0.888084886438259}
  - {level_px: 40, silhouette_iou: 0.9516699410609037, face_iou: 0.8999470503590492}
  - {level_px: 80, silhouette_iou: 0.952773576620969, face_iou: 0.8866431259250788}
  - {level_px: 160, silhouette_iou: 0.9500176594526788, face_iou: 0.8812618986641296}
  - {level_px: 320, silhouette_iou: 0.9499295335910045, face_iou: 0.8767664942278812}
- step: 1307
  train_time_s: 599.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9797077922077922, face_iou: 0.9452859042553191}
  - {level_px: 40, silhouette_iou: 0.978067575577949, face_iou: 0.9459772682760449}
  - {level_px: 80, silhouette_iou: 0.9785815811400285, face_iou: 0.9339123605625393}
  - {level_px: 160, silhouette_iou: 0.9751744875383506, face_iou: 0.9255519634206126}
  - {level_px: 320, silhouette_iou: 0.979690348578507, face_iou: 0.9330539782298333}
- step: 2016
  train_time_s: 900.0
  eval:
  - {level_px: 20, silhouette_iou: 0.9821138211382113, face_iou: 0.9502515636851467}
  - {level_px: 40, silhouette_iou: 0.9856972586412396, face_iou: 0.9649026012153289}
  - {level_px: 80, silhouette_iou: 0.9861028976936724, face_iou: 0.9600533173198852}
  - {level_px: 160, silhouette_iou: 0.9828406952286062, face_iou: 0.953964819514604}
  - {level_px: 320, silhouette_iou: 0.9870261131631659, face_iou: 0.9598796728217203}
- step: 2555
  train_time_s: 1199.9
  eval:
  - {level_px: 20, silhouette_iou: 0.985353946297803, face_iou: 0.9465751333268955}
  - {level_px: 40, silhouette_iou: 0.9866905045689313, face_iou: 0.9768161256358198}
  - {level_px: 80, silhouette_iou: 0.9870802307806105, face_iou: 0.9693250351628845}
  - {level_px: 160, silhouette_iou: 0.9835490697903337, face_iou: 0.9639226705944248}
  - {level_px: 320, silhouette_iou: 0.9893571027770879, face_iou: 0.9733089858828712}
