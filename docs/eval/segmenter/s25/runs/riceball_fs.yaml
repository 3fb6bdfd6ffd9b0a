segnet:
  product: riceball
  num_classes: 6
  architecture: lite0
  input_px: 96
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.0002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.3, look_prob: 0.8,
  shapes_prob: 0.5, gamma_prob: 0.5, face_shade_prob: 0.5, seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0,
  eval_frames: 32}
step: 12904
train_time_s: 8070.2
commands: [c2f_train_segmenter --product riceball --out runs/s20/riceball_lite --architecture lite0 --budget-min
    45 --seed 0 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume runs/s20/riceball_lite.pt
    --out runs/s21/riceball_r --budget-min 50 --lr 3e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter
    --resume c2f_pose_ros/models/weights/riceball_segnet.pt --out runs/s25/riceball_fs --budget-min 40
    --lr 2e-4 --threads 1 --eval-every-s 600]
history:
- step: 1140
  train_time_s: 599.8
  eval:
    mean_surface_iou: 0.4749765342179691
    per_class: {front: 0.33363959786754416, back: 0.6979594196196311, bottom: 0.44691630579377883, left: 0.472869851982514,
      right: 0.4234974958263773}
    silhouette_iou: 0.5761804183716664
- step: 2253
  train_time_s: 1199.6
  eval:
    mean_surface_iou: 0.5491624145116598
    per_class: {front: 0.490726429675425, back: 0.7266065721061081, bottom: 0.6689803286852589, left: 0.3801201529219006,
      right: 0.4793785891696066}
    silhouette_iou: 0.655218396180648
- step: 3383
  train_time_s: 1799.7
  eval:
    mean_surface_iou: 0.6079953181451204
    per_class: {front: 0.5311214216930754, back: 0.7895726165151808, bottom: 0.665561897747499, left: 0.559403931270415,
      right: 0.4943167234994317}
    silhouette_iou: 0.7117677296630134
- step: 4406
  train_time_s: 2399.4
  eval:
    mean_surface_iou: 0.6655958280108729
    per_class: {front: 0.6435599671294494, back: 0.8257148340049895, bottom: 0.6859810772370293, left: 0.6067595707192055,
      right: 0.5659636909636909}
    silhouette_iou: 0.7835499589125126
- step: 4981
  train_time_s: 2691.3
  eval:
    mean_surface_iou: 0.672202624956425
    per_class: {front: 0.6276984688337435, back: 0.8768509675192822, bottom: 0.7482460434002284, left: 0.5293427885420738,
      right: 0.5788748564867968}
    silhouette_iou: 0.7838624892157677
- step: 6213
  train_time_s: 3291.1
  eval:
    mean_surface_iou: 0.6413045779875957
    per_class: {front: 0.5606579153713458, back: 0.865644895071917, bottom: 0.6058416446163241, left: 0.5253178842825973,
      right: 0.6490605505957939}
    silhouette_iou: 0.7507109160543748
- step: 7346
  train_time_s: 3890.8
  eval:
    mean_surface_iou: 0.6758637812695528
    per_class: {front: 0.615980198019802, back: 0.9152014426820771, bottom: 0.7334009620733662, left: 0.5841498674805237,
      right: 0.5305864360919946}
    silhouette_iou: 0.7778342782332152
- step: 8332
  train_time_s: 4490.3
  eval:
    mean_surface_iou: 0.6928980021391967
    per_class: {front: 0.6565774034029, back: 0.9060596734482311, bottom: 0.7116062108559499, left: 0.5517939757361555,
      right: 0.6384527472527473}
    silhouette_iou: 0.8155835828534116
- step: 9567
  train_time_s: 5090.2
  eval:
    mean_surface_iou: 0.6900477062861116
    per_class: {front: 0.647330731232613, back: 0.8611685171395344, bottom: 0.7767422156322813, left: 0.587783050033035,
      right: 0.5772140173930942}
    silhouette_iou: 0.7787627416728701
- step: 10382
  train_time_s: 5682.0
  eval:
    mean_surface_iou: 0.7049768927811921
    per_class: {front: 0.6649807097568292, back: 0.9196864676857022, bottom: 0.7036509119181056, left: 0.6066275500615982,
      right: 0.629938824483726}
    silhouette_iou: 0.8211815281553513
- step: 11034
  train_time_s: 6281.3
  eval:
    mean_surface_iou: 0.7540810671288372
    per_class: {front: 0.7250055617352614, back: 0.9442898345392906, bottom: 0.7958278302685495, left: 0.6318134462350099,
      right: 0.6734686628660735}
    silhouette_iou: 0.8450271049701572
- step: 11631
  train_time_s: 6880.6
  eval:
    mean_surface_iou: 0.6981102641582873
    per_class: {front: 0.6078811612757465, back: 0.9274277499628216, bottom: 0.744556541727859, left: 0.6151721559995016,
      right: 0.5955137118255072}
    silhouette_iou: 0.7857233712381388
- step: 12283
  train_time_s: 7480.6
  eval:
    mean_surface_iou: 0.7184108491771173
    per_class: {front: 0.6527014930321483, back: 0.8575481037193554, bottom: 0.8011307928622786, left: 0.6516954911115495,
      right: 0.6289783651602546}
    silhouette_iou: 0.7932390414536091
- step: 12904
  train_time_s: 8070.2
  eval:
    mean_surface_iou: 0.6511643772805707
    per_class: {front: 0.6949553714620685, back: 0.8699191119233763, bottom: 0.626828117628558, left: 0.46203955021326093,
      right: 0.6020797351755901}
    silhouette_iou: 0.7470297001787537
