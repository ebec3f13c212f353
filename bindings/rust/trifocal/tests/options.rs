//! Options by name: the library's table (option_table, OptionKey::info,
//! the enums' names) and Problem::set_option_by_name, which must agree with
//! the typed Setting API.
use trifocal::{
    option_table, CameraMethod, EpipoleMethod, Error, Loss, OptionInfo, OptionKey, OptionType,
    Problem, Sampler, Setting,
};

#[test]
fn every_key_has_a_row_and_the_defaults_are_a_new_problems() {
    let table = option_table();
    assert_eq!(table.len(), 17, "{table:#?}");
    let p = Problem::new().unwrap();
    for (i, info) in table.iter().enumerate() {
        assert_eq!(info.key, i as i32 + 1, "keys are 1 .. count in order");
        let key = OptionKey::from_key(info.key).expect("a variant for every key");
        assert_eq!(key as i32, info.key);
        assert_eq!(&key.info(), info);
        assert_eq!(OptionKey::from_name(info.name), Some(key));
        assert_eq!(
            OptionKey::from_name(&info.name.replace('_', "-")),
            Some(key)
        );
        assert!(!info.help.is_empty(), "{info:?}");
        assert!(info.min <= info.max, "{info:?}");
        assert_eq!(p.option(key).unwrap(), info.default, "{info:?}");
        assert_eq!(p.option_by_name(info.name).unwrap(), info.default);
        assert_eq!(info.value_names().is_empty(), info.kind != OptionType::Enum);
    }
    assert_eq!(OptionKey::CameraMethod.name(), "camera_method");
    assert_eq!(OptionKey::from_key(0), None);
    assert_eq!(OptionKey::from_name("no_such_option"), None);
    assert!(OptionInfo::of(999).is_none() && OptionInfo::by_name("x\0y").is_none());
}

#[test]
fn enum_names_come_from_the_table() {
    assert_eq!(
        OptionKey::CameraMethod.info().value_names(),
        [
            CameraMethod::Recompute.name(),
            CameraMethod::ClosedForm.name(),
            CameraMethod::Direct.name()
        ]
    );
    assert_eq!(CameraMethod::ClosedForm.name(), "closed-form");
    assert_eq!(Sampler::SixPoint.name(), "six-point");
    assert_eq!(Loss::Cauchy.name(), "cauchy");
    assert_eq!(EpipoleMethod::Algebraic.name(), "algebraic");
    assert_eq!(OptionKey::MaxIterations.info().value_name(3), None);
}

/// Every option, set through its typed Setting and through its Display
/// (`name=value`) by name, ends with the same value.
#[test]
fn by_name_agrees_with_typed_settings() {
    let settings = [
        Setting::EquationsPerPoint(9),
        Setting::CameraMethod(CameraMethod::ClosedForm),
        Setting::LineReweight(2),
        Setting::TriangulationIterations(5),
        Setting::MaxIterations(50),
        Setting::FunctionTolerance(1e-10),
        Setting::ParameterTolerance(2.5e-11),
        Setting::GradientTolerance(1e-12),
        Setting::InitialDamping(1e-3),
        Setting::Loss(Loss::Huber),
        Setting::LossScale(2.0),
        Setting::RansacMaxSamples(500),
        Setting::RansacSampler(Sampler::SixPoint),
        Setting::RansacLocalRounds(0),
        Setting::Epipoles(EpipoleMethod::Paper),
        Setting::PointReweight(3),
        Setting::NoiseSigma(0.75),
    ];
    assert_eq!(settings.len(), option_table().len(), "one of each");
    for s in settings {
        let text = s.to_string();
        let (name, value) = text.split_once('=').unwrap();
        assert_eq!(name, s.key().name());
        let mut by_name = Problem::new().unwrap();
        by_name.set_option_by_name(name, value).unwrap();
        let mut typed = Problem::new().unwrap();
        typed.set_option(s).unwrap();
        let v = by_name.option(s.key()).unwrap();
        assert_eq!(v, typed.option(s.key()).unwrap(), "{text}");
        assert_eq!(v, s.value(), "{text}");
    }
    assert_eq!(
        Setting::CameraMethod(CameraMethod::Direct).to_string(),
        "camera_method=direct"
    );
    assert_eq!(Setting::MaxIterations(7).to_string(), "max_iterations=7");
    assert_eq!(Setting::LossScale(0.5).to_string(), "loss_scale=0.5");
}

/// TFT_OPTION_MIN_OR_MAX: the option takes its min and its max, nothing
/// between (equations_per_point: 4 or 9).
#[test]
fn min_or_max_options_take_only_their_bounds() {
    let table = option_table();
    let flagged: Vec<&OptionInfo> = table.iter().filter(|o| o.min_or_max).collect();
    assert_eq!(flagged.len(), 1, "{flagged:#?}");
    let info = flagged[0];
    assert_eq!(
        (info.name, info.min, info.max),
        ("equations_per_point", 4.0, 9.0)
    );
    assert!(info.default == info.min || info.default == info.max);
    let mut p = Problem::new().unwrap();
    for v in [info.min, info.max] {
        p.set_option_raw(info.key, v).unwrap();
        assert_eq!(p.option_raw(info.key).unwrap(), v);
    }
    for v in (info.min as i32 + 1)..(info.max as i32) {
        let e = p.set_option_raw(info.key, f64::from(v)).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument(_)), "{v}: {e:?}");
    }
    assert_eq!(p.option_raw(info.key).unwrap(), info.max);
    let sigma = OptionKey::NoiseSigma.info();
    assert!(!sigma.min_or_max && sigma.kind == OptionType::Real);
    assert_eq!(
        (sigma.name, sigma.min, sigma.default),
        ("noise_sigma", 0.0, 0.0)
    );
}

#[test]
fn by_name_spellings_and_errors() {
    let mut p = Problem::new().unwrap();
    p.set_option_by_name("camera-method", "closed_form")
        .unwrap();
    assert_eq!(
        p.option(OptionKey::CameraMethod).unwrap(),
        CameraMethod::ClosedForm as i32 as f64
    );
    // an enum option also takes its number
    p.set_option_by_name("loss", " 2 ").unwrap();
    assert_eq!(
        p.option(OptionKey::Loss).unwrap(),
        Loss::Cauchy as i32 as f64
    );

    let e = p.set_option_by_name("no_such_option", "1").unwrap_err();
    assert!(matches!(e, Error::InvalidArgument(_)), "{e:?}");
    assert!(
        e.message().contains("no_such_option") && e.message().contains("camera_method"),
        "the message lists the options: {e}"
    );
    assert!(matches!(
        p.option_by_name("no_such_option"),
        Err(Error::InvalidArgument(_))
    ));
    let e = p.set_option_by_name("camera_method", "best").unwrap_err();
    assert!(matches!(e, Error::InvalidArgument(_)), "{e:?}");
    assert!(
        e.message().contains("recompute, closed-form, direct"),
        "{e}"
    );
    let e = p.set_option_by_name("max_iterations", "many").unwrap_err();
    assert!(e.message().contains("a number"), "{e}");
    // the range is the library's, and so is the message
    let e = p
        .set_option_by_name("equations_per_point", "5")
        .unwrap_err();
    assert!(matches!(e, Error::InvalidArgument(_)), "{e:?}");
    assert!(e.message().contains("equations_per_point"), "{e}");
    assert!(matches!(
        p.set_option_by_name("loss_scale", "NaN"),
        Err(Error::NonFinite(_))
    ));
    assert_eq!(
        p.option(OptionKey::EquationsPerPoint).unwrap(),
        OptionKey::EquationsPerPoint.info().default,
        "a refused value leaves the option alone"
    );
}
