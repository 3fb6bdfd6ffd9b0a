decoder:
  product: cupsoup
  num_classes: 7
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
  bf16: true, seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 6765
train_time_s: 2858.7
commands: [c2f_train_decoder --product cupsoup --out runs/s17/cupsoup_crop --budget-min 48 --seed 0 --threads
    1 --eval-every-s 600]
history:
- step: 1294
  train_time_s: 599.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9680589680589681, face_iou: 0.8917099020921376}
  - {level_px: 40, silhouette_iou: 0.9721725303120652, face_iou: 0.8848398624068711}
  - {level_px: 80, silhouette_iou: 0.9722222222222222, face_iou: 0.869615470949634}
  - {level_px: 160, silhouette_iou: 0.9713726841030436, face_iou: 0.8639586544828403}
  - {level_px: 320, silhouette_iou: 0.9707766127381959, face_iou: 0.8651617135304314}
- step: 2463
  train_time_s: 1199.2
  eval:
  - {level_px: 20, silhouette_iou: 0.9730171708912511, face_iou: 0.930438501827667}
  - {level_px: 40, silhouette_iou: 0.9784903405696076, face_iou: 0.9230109392805317}
  - {level_px: 80, silhouette_iou: 0.9800761358580116, face_iou: 0.9200748410295541}
  - {level_px: 160, silhouette_iou: 0.979069422834704, face_iou: 0.9160384207456014}
  - {level_px: 320, silhouette_iou: 0.9785770554716021, face_iou: 0.9161465947741693}
- step: 3962
  train_time_s: 1798.8
  eval:
  - {level_px: 20, silhouette_iou: 0.9787755102040816, face_iou: 0.9499177488740479}
  - {level_px: 40, silhouette_iou: 0.9834990059642147, face_iou: 0.9494684465029198}
  - {level_px: 80, silhouette_iou: 0.9854686961233436, face_iou: 0.9440896809935838}
  - {level_px: 160, silhouette_iou: 0.9813674520359377, face_iou: 0.9354277019172293}
  - {level_px: 320, silhouette_iou: 0.9867335040993014, face_iou: 0.9481927088814945}
- step: 5586
  train_time_s: 2398.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9844262295081967, face_iou: 0.9534270068390015}
  - {level_px: 40, silhouette_iou: 0.9870337123478955, face_iou: 0.9629446907586464}
  - {level_px: 80, silhouette_iou: 0.9905487654015538, face_iou: 0.9622780517200765}
  - {level_px: 160, silhouette_iou: 0.9861740343427111, face_iou: 0.9505214251884979}
  - {level_px: 320, silhouette_iou: 0.9905456377240727, face_iou: 0.9664069461316362}
- step: 6765
  train_time_s: 2858.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9835931091058244, face_iou: 0.9583948833536434}
  - {level_px: 40, silhouette_iou: 0.9858537557282328, face_iou: 0.9665163632232622}
  - {level_px: 80, silhouette_iou: 0.9906486566721092, face_iou: 0.9683241646625271}
  - {level_px: 160, silhouette_iou: 0.9860372750484132, face_iou: 0.9561820434408124}
  - {level_px: 320, silhouette_iou: 0.9910669029984855, face_iou: 0.9711223512005147}
