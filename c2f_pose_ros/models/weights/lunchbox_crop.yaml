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
  bf16: true, seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 3079
train_time_s: 3561.7
commands: [c2f_train_decoder --product lunchbox --out runs/s17/lunchbox_crop --budget-min 60 --seed 0
    --threads 1 --eval-every-s 600]
history:
- step: 523
  train_time_s: 599.1
  eval:
  - {level_px: 20, silhouette_iou: 0.9178443113772455, face_iou: 0.6971280950498955}
  - {level_px: 40, silhouette_iou: 0.9188773093320701, face_iou: 0.696039696286354}
  - {level_px: 80, silhouette_iou: 0.914886382116826, face_iou: 0.690259402513616}
  - {level_px: 160, silhouette_iou: 0.9168057616793548, face_iou: 0.6911175642318061}
  - {level_px: 320, silhouette_iou: 0.9160724151902464, face_iou: 0.690953418238856}
- step: 1077
  train_time_s: 1199.1
  eval:
  - {level_px: 20, silhouette_iou: 0.9565217391304348, face_iou: 0.7839750017393362}
  - {level_px: 40, silhouette_iou: 0.9503950573278679, face_iou: 0.7719220942115285}
  - {level_px: 80, silhouette_iou: 0.9482607987442804, face_iou: 0.762714491523116}
  - {level_px: 160, silhouette_iou: 0.9495193911052152, face_iou: 0.7634872565638309}
  - {level_px: 320, silhouette_iou: 0.9478766420010941, face_iou: 0.7633070261052156}
- step: 1585
  train_time_s: 1798.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9649975692756442, face_iou: 0.8297342860771456}
  - {level_px: 40, silhouette_iou: 0.9630250089745124, face_iou: 0.8257765353501322}
  - {level_px: 80, silhouette_iou: 0.9639756749891673, face_iou: 0.8249380801614195}
  - {level_px: 160, silhouette_iou: 0.9647393010652214, face_iou: 0.8233446631652782}
  - {level_px: 320, silhouette_iou: 0.9630188082525627, face_iou: 0.8216511202669412}
- step: 2091
  train_time_s: 2398.1
  eval:
  - {level_px: 20, silhouette_iou: 0.9756986634264885, face_iou: 0.9112697608895542}
  - {level_px: 40, silhouette_iou: 0.9766022380467956, face_iou: 0.9029418629113662}
  - {level_px: 80, silhouette_iou: 0.9763604324711785, face_iou: 0.9049986454978438}
  - {level_px: 160, silhouette_iou: 0.9761660236995321, face_iou: 0.9014308862081652}
  - {level_px: 320, silhouette_iou: 0.9764327898252458, face_iou: 0.9008343982072601}
- step: 2595
  train_time_s: 2998.1
  eval:
  - {level_px: 20, silhouette_iou: 0.9819951338199513, face_iou: 0.9142163258508237}
  - {level_px: 40, silhouette_iou: 0.9821096235816774, face_iou: 0.9216417093706084}
  - {level_px: 80, silhouette_iou: 0.9816051008800815, face_iou: 0.9221397988469618}
  - {level_px: 160, silhouette_iou: 0.9815437120639459, face_iou: 0.9168940566343127}
  - {level_px: 320, silhouette_iou: 0.9823445392723754, face_iou: 0.9231012380578042}
- step: 3079
  train_time_s: 3561.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9834388699464198, face_iou: 0.9305065155211677}
  - {level_px: 40, silhouette_iou: 0.9841871091871092, face_iou: 0.9342648063876082}
  - {level_px: 80, silhouette_iou: 0.9835839467490218, face_iou: 0.9327557334908505}
  - {level_px: 160, silhouette_iou: 0.9831166398141556, face_iou: 0.9303156728624336}
  - {level_px: 320, silhouette_iou: 0.9840575976342628, face_iou: 0.9331782947994608}
