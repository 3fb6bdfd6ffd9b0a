decoder:
  product: sandwich
  num_classes: 7
  architecture: crop
  diameter_m: 0.180953
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [12, 24, 48, 96, 192]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.0005, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 400.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05}
step: 2690
train_time_s: 1901.6
commands: [c2f_train_decoder --resume /work/main/runs/sandwich_crop.pt --out /work/main/runs/sandwich_crop
    --budget-min 12 --lr 5e-4 --eval-every-s 400]
history:
- step: 389
  train_time_s: 300.1
  eval:
  - {level_px: 20, silhouette_iou: 0.8744047619047619, face_iou: 0.7152496067928715}
  - {level_px: 40, silhouette_iou: 0.8547083884236815, face_iou: 0.7028377607295043}
  - {level_px: 80, silhouette_iou: 0.8556134047077804, face_iou: 0.6934750793311745}
  - {level_px: 160, silhouette_iou: 0.8518286619277374, face_iou: 0.6931311010435376}
  - {level_px: 320, silhouette_iou: 0.8484932169658018, face_iou: 0.6890352767839724}
- step: 793
  train_time_s: 599.8
  eval:
  - {level_px: 20, silhouette_iou: 0.9174641148325359, face_iou: 0.8006266161991493}
  - {level_px: 40, silhouette_iou: 0.9034391534391535, face_iou: 0.7873603403356079}
  - {level_px: 80, silhouette_iou: 0.90292752457878, face_iou: 0.786678007890377}
  - {level_px: 160, silhouette_iou: 0.9039989019033675, face_iou: 0.7887676858765809}
  - {level_px: 320, silhouette_iou: 0.9023717507423791, face_iou: 0.7854084219767897}
- step: 1300
  train_time_s: 900.0
  eval:
  - {level_px: 20, silhouette_iou: 0.9315634218289085, face_iou: 0.8570110416858455}
  - {level_px: 40, silhouette_iou: 0.9140232524759581, face_iou: 0.8450858860579742}
  - {level_px: 80, silhouette_iou: 0.9131458749643163, face_iou: 0.845185035812869}
  - {level_px: 160, silhouette_iou: 0.9124742295643792, face_iou: 0.8405296454593759}
  - {level_px: 320, silhouette_iou: 0.9176932948704547, face_iou: 0.8472397250158369}
- step: 2179
  train_time_s: 1587.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9705882352941176, face_iou: 0.9327464508141078}
  - {level_px: 40, silhouette_iou: 0.9679709925970691, face_iou: 0.9341185227005359}
  - {level_px: 80, silhouette_iou: 0.9619797525309336, face_iou: 0.9268091560151572}
  - {level_px: 160, silhouette_iou: 0.9616943047947775, face_iou: 0.9207771411324212}
  - {level_px: 320, silhouette_iou: 0.9631735375362775, face_iou: 0.9245276147829391}
