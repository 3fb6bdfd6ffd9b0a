segnet:
  product: riceball
  num_classes: 6
  architecture: lite0
  input_px: 128
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.0002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.6, border_prob: 0.3,
  look_prob: 0.8, shapes_prob: 0.5, gamma_prob: 0.5, face_shade_prob: 0.0, seed: 0, eval_every_s: 1500.0,
  checkpoint_every_s: 120.0, eval_frames: 32, ema_decay: 0.999}
step: 60417
train_time_s: 36621.4
commands: [c2f_train_segmenter --product riceball --out runs/s20/riceball_lite --architecture lite0 --budget-min
    45 --seed 0 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume runs/s20/riceball_lite.pt
    --out runs/s21/riceball_r --budget-min 50 --lr 3e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter
    --resume c2f_pose_ros/models/weights/riceball_segnet.pt --out runs/s30seg/riceball_ft --budget-min
    40 --lr 2e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume runs/s30seg/riceball_ft.pt
    --out runs/s31seg/riceball_ft2 --budget-min 70 --lr 2e-4 --threads 1 --eval-every-s 900, c2f_train_segmenter
    --resume runs/s31seg/riceball_ft2.pt --out runs/s32seg/riceball_ema --budget-min 80 --lr 2e-4 --threads
    1 --eval-every-s 900 --ema-decay 0.9995, c2f_train_segmenter --resume runs/s32seg/riceball_ema.pt
    --out runs/s35seg/riceball_128 --input-px 128 --budget-min 70 --lr 2e-4 --threads 1 --eval-every-s
    900 --ema-decay 0.999, c2f_train_segmenter --resume runs/s35seg/riceball_128.pt --out runs/s36seg/riceball_fv6
    --budget-min 80 --lr 2e-4 --threads 1 --eval-every-s 1200 --ema-decay 0.999 --full-view-prob 0.6,
  c2f_train_segmenter --resume c2f_pose_ros/models/weights/riceball_segnet.pt --out runs/s37seg/riceball_bv
    --budget-min 100 --lr 2e-4 --threads 1 --eval-every-s 1500 --ema-decay 0.999 --full-view-prob 0.6
    --border-prob 0.3, c2f_train_segmenter --resume runs/s37seg/riceball_bv.pt --out runs/s39seg/riceball_bv
    --budget-min 100 --lr 2e-4 --threads 1 --eval-every-s 1500 --ema-decay 0.999 --border-prob 0.3 --full-view-prob
    0.6]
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
- step: 12478
  train_time_s: 6281.7
  eval:
    mean_surface_iou: 0.7141104012720726
    per_class: {front: 0.6452688488724335, back: 0.9298342172854331, bottom: 0.7229711328976035, left: 0.5892035779295767,
      right: 0.6832742293753167}
    silhouette_iou: 0.816921001349123
- step: 14547
  train_time_s: 6881.5
  eval:
    mean_surface_iou: 0.7133819002652865
    per_class: {front: 0.656805396804052, back: 0.8677940046118371, bottom: 0.7773043601761114, left: 0.617712887234087,
      right: 0.6472928525003446}
    silhouette_iou: 0.8048611997099835
- step: 16433
  train_time_s: 7481.4
  eval:
    mean_surface_iou: 0.7282552971390488
    per_class: {front: 0.6508832655621647, back: 0.9331650156434796, bottom: 0.8024882811123251, left: 0.6135101198203758,
      right: 0.6412298035568987}
    silhouette_iou: 0.8297303756490756
- step: 18407
  train_time_s: 8075.8
  eval:
    mean_surface_iou: 0.7367693996562318
    per_class: {front: 0.6869532701808457, back: 0.9183467161983349, bottom: 0.831271576524741, left: 0.5956312835628054,
      right: 0.6516441518144322}
    silhouette_iou: 0.8240969207225243
- step: 20719
  train_time_s: 8975.5
  eval:
    mean_surface_iou: 0.7293813649636798
    per_class: {front: 0.6555482886418138, back: 0.9208570617411781, bottom: 0.7775823702533917, left: 0.6316414551818977,
      right: 0.6612776490001179}
    silhouette_iou: 0.8297086082802151
- step: 23079
  train_time_s: 9874.9
  eval:
    mean_surface_iou: 0.732505510153876
    per_class: {front: 0.6862927490296057, back: 0.8643024247696427, bottom: 0.8067722013203663, left: 0.6509708096684718,
      right: 0.6541893659812938}
    silhouette_iou: 0.8054714188467615
- step: 25249
  train_time_s: 10774.4
  eval:
    mean_surface_iou: 0.709488131247589
    per_class: {front: 0.6343565670193905, back: 0.8736347061529811, bottom: 0.8103073808209093, left: 0.6478973782123388,
      right: 0.5812446240323258}
    silhouette_iou: 0.7885766740081895
- step: 27496
  train_time_s: 11673.8
  eval:
    mean_surface_iou: 0.7395374535999484
    per_class: {front: 0.662538911504122, back: 0.9365661217544424, bottom: 0.8047128341860633, left: 0.6569987667371389,
      right: 0.6368706338179755}
    silhouette_iou: 0.8304364873978576
- step: 29001
  train_time_s: 12266.4
  eval:
    mean_surface_iou: 0.733395448137302
    per_class: {front: 0.6662574752514274, back: 0.8699870469611155, bottom: 0.8280317727588857, left: 0.6675182240623693,
      right: 0.6351827216527115}
    silhouette_iou: 0.8095178471372272
- step: 30722
  train_time_s: 13165.6
  eval:
    mean_surface_iou: 0.744770639089983
    per_class: {front: 0.6992794454120138, back: 0.8861913427455175, bottom: 0.8285876588795001, left: 0.6814980937429918,
      right: 0.628296654669892}
    silhouette_iou: 0.8140673513255314
    trained_weights_surface_iou: 0.7526492499879095
- step: 32473
  train_time_s: 14065.6
  eval:
    mean_surface_iou: 0.7459554730428002
    per_class: {front: 0.6946449748425501, back: 0.8778938006174581, bottom: 0.8583859038503372, left: 0.6775125903218743,
      right: 0.6213400955817809}
    silhouette_iou: 0.8158409182339335
    trained_weights_surface_iou: 0.7348416071711548
- step: 33945
  train_time_s: 14964.8
  eval:
    mean_surface_iou: 0.7348772502387032
    per_class: {front: 0.6723308495126123, back: 0.8803793726813972, bottom: 0.8617501456027956, left: 0.6790436757045546,
      right: 0.5808822076921557}
    silhouette_iou: 0.8028771261533416
    trained_weights_surface_iou: 0.7409668427053879
- step: 35354
  train_time_s: 15863.9
  eval:
    mean_surface_iou: 0.7327589631381565
    per_class: {front: 0.6715087145342072, back: 0.8808876850415299, bottom: 0.8608256847186163, left: 0.67282760454757,
      right: 0.5777451268488588}
    silhouette_iou: 0.8002898413748563
    trained_weights_surface_iou: 0.743136770679186
- step: 37167
  train_time_s: 16762.9
  eval:
    mean_surface_iou: 0.7388033170130743
    per_class: {front: 0.6724750698733654, back: 0.8815143544973998, bottom: 0.8634703863287811, left: 0.6745135242465693,
      right: 0.6020432501192559}
    silhouette_iou: 0.808310725238214
    trained_weights_surface_iou: 0.7638101131289843
- step: 37687
  train_time_s: 17040.5
  eval:
    mean_surface_iou: 0.7500968628368704
    per_class: {front: 0.7189313012247905, back: 0.8810153901492768, bottom: 0.8597631846578527, left: 0.6666374704388193,
      right: 0.6241369677136129}
    silhouette_iou: 0.8243767330516236
    trained_weights_surface_iou: 0.7508821991342833
- step: 38685
  train_time_s: 17940.1
  eval:
    mean_surface_iou: 0.8327568167996772
    per_class: {front: 0.7666499235142354, back: 0.9758854166666666, bottom: 0.8753564460453249, left: 0.7892541586455403,
      right: 0.7566381391266184}
    silhouette_iou: 0.8805616523515307
    trained_weights_surface_iou: 0.8138173297827829
- step: 39612
  train_time_s: 18839.6
  eval:
    mean_surface_iou: 0.8347046368295985
    per_class: {front: 0.7368234189248002, back: 0.9803021726825445, bottom: 0.8843362733057943, left: 0.8034372181581321,
      right: 0.7686241010767214}
    silhouette_iou: 0.8725582810806013
    trained_weights_surface_iou: 0.797165400163952
- step: 40575
  train_time_s: 19739.1
  eval:
    mean_surface_iou: 0.8160449790480312
    per_class: {front: 0.7091414013908334, back: 0.9725562350989945, bottom: 0.8738170347003155, left: 0.7912748424624334,
      right: 0.7334353815875793}
    silhouette_iou: 0.868014185747004
    trained_weights_surface_iou: 0.8225614382252646
- step: 41417
  train_time_s: 21134.9
  eval:
    mean_surface_iou: 0.8119913364256449
    per_class: {front: 0.7150198767068042, back: 0.9776496535435806, bottom: 0.8786425810288433, left: 0.7926549718891007,
      right: 0.695989598959896}
    silhouette_iou: 0.862479904941637
    trained_weights_surface_iou: 0.7744259825039839
- step: 42272
  train_time_s: 22332.5
  eval:
    mean_surface_iou: 0.8239789109897245
    per_class: {front: 0.7102962015691425, back: 0.9710101123498476, bottom: 0.8827739662525496, left: 0.8305395495023573,
      right: 0.7252747252747253}
    silhouette_iou: 0.8762816847722508
    trained_weights_surface_iou: 0.8245003363289204
- step: 43321
  train_time_s: 23531.2
  eval:
    mean_surface_iou: 0.810601338901237
    per_class: {front: 0.7275691064376895, back: 0.9712267580762439, bottom: 0.8781802739928363, left: 0.753529160131185,
      right: 0.72250139586823}
    silhouette_iou: 0.8703368068891308
    trained_weights_surface_iou: 0.7996626252463541
- step: 45125
  train_time_s: 24691.0
  eval:
    mean_surface_iou: 0.8046298373242665
    per_class: {front: 0.7120316263845188, back: 0.9718720528815789, bottom: 0.8800399127831775, left: 0.7499701378437135,
      right: 0.709235456728344}
    silhouette_iou: 0.8611277172184841
    trained_weights_surface_iou: 0.7974907996968797
- step: 47088
  train_time_s: 26189.7
  eval:
    mean_surface_iou: 0.8164697736946842
    per_class: {front: 0.7419851538620642, back: 0.9725361673425975, bottom: 0.8926497244109052, left: 0.7081548854254051,
      right: 0.7670229374324486}
    silhouette_iou: 0.887138410143497
    trained_weights_surface_iou: 0.7592264140906675
- step: 48555
  train_time_s: 27688.2
  eval:
    mean_surface_iou: 0.8141358711903617
    per_class: {front: 0.7396065032447431, back: 0.9757698745132728, bottom: 0.8788170055452865, left: 0.7392283993194464,
      right: 0.7372575733290592}
    silhouette_iou: 0.8806588148693412
    trained_weights_surface_iou: 0.8155468024412977
- step: 50310
  train_time_s: 29186.6
  eval:
    mean_surface_iou: 0.8201670819823708
    per_class: {front: 0.746277395726898, back: 0.9729692360871068, bottom: 0.8882644628099173, left: 0.7344890097439384,
      right: 0.7588353055439931}
    silhouette_iou: 0.8913772022629222
    trained_weights_surface_iou: 0.8179118336247921
- step: 52461
  train_time_s: 30653.3
  eval:
    mean_surface_iou: 0.8193338573872613
    per_class: {front: 0.7518156311699707, back: 0.9650910276988576, bottom: 0.8708861687312175, left: 0.7366995680297231,
      right: 0.7721768913065378}
    silhouette_iou: 0.8982672150217075
    trained_weights_surface_iou: 0.8144176514432664
- step: 54341
  train_time_s: 32152.1
  eval:
    mean_surface_iou: 0.8182624556805841
    per_class: {front: 0.7232800379195136, back: 0.9722832384938686, bottom: 0.8772071806945262, left: 0.7409797328001454,
      right: 0.7775620884948669}
    silhouette_iou: 0.8862891770709866
    trained_weights_surface_iou: 0.8027015376133063
- step: 56616
  train_time_s: 33650.5
  eval:
    mean_surface_iou: 0.8174667186542839
    per_class: {front: 0.7349845344166936, back: 0.9688203840929801, bottom: 0.8691178086205003, left: 0.7299884506041222,
      right: 0.7844224155371232}
    silhouette_iou: 0.8900602361917799
    trained_weights_surface_iou: 0.8448673536744618
- step: 58141
  train_time_s: 35148.3
  eval:
    mean_surface_iou: 0.8567162180148955
    per_class: {front: 0.8506763368445288, back: 0.9698973302414593, bottom: 0.8676780758556891, left: 0.741501321270211,
      right: 0.8538280258625899}
    silhouette_iou: 0.9387382516181358
    trained_weights_surface_iou: 0.8526440854271723
- step: 60417
  train_time_s: 36621.4
  eval:
    mean_surface_iou: 0.817958734075044
    per_class: {front: 0.7305279124819011, back: 0.9771487336807795, bottom: 0.8540527100944804, left: 0.7370597139694087,
      right: 0.791004600148651}
    silhouette_iou: 0.881027639277899
    trained_weights_surface_iou: 0.8169676902898658
