//! The vehicle speed signal of `rtdas advise --dbc FILE --speed-signal MESSAGE.SIGNAL`:
//! the DBC file read and parsed (`can-dbc`), the message and signal found, and their
//! layout, unit (or `--speed-unit`'s) and value codes (`VAL_`) checked into an
//! [`rtdas_advisor::SpeedSignal`], which decodes the frames. Every error names the file and
//! says what to change.

use std::borrow::Cow;
use std::fs;
use std::path::Path;

use anyhow::{anyhow, bail, Context, Result};
use can_dbc::{
    Dbc, Message, MessageId, MultiplexIndicator, Signal, SignalExtendedValueType, ValueType,
};
use rtdas_adasis::{ByteOrder, CanId};
use rtdas_advisor::{SignalLayout, SignalSpec, SpeedSignal, SpeedUnit, ValueCode};

/// How many names an unknown message or signal lists, the closest first.
const NAMES_LISTED: usize = 8;

/// The speed signal `name` (`MESSAGE.SIGNAL`) of the DBC file at `path`, in
/// `unit_given` (`--speed-unit`) where the DBC gives no speed unit.
pub fn speed_signal(path: &Path, name: &str, unit_given: Option<SpeedUnit>) -> Result<SpeedSignal> {
    let Some((message_name, signal_name)) = name.split_once('.') else {
        bail!("--speed-signal {name:?} is not MESSAGE.SIGNAL (e.g. VehicleSpeed.Speed)");
    };
    let dbc = read(path)?;
    let file = path.display();
    let message =
        named(&dbc.messages, message_name).map_err(|missing| anyhow!("{file} {missing}"))?;
    let signal = named(&message.signals, signal_name)
        .map_err(|missing| anyhow!("{file}: message {message_name} {missing}"))?;
    let id = match message.id {
        MessageId::Standard(raw) => CanId::standard(raw),
        MessageId::Extended(raw) => CanId::extended(raw),
    }
    .ok_or_else(|| {
        anyhow!(
            "{file}: message {message_name} has no valid CAN id ({:?})",
            message.id
        )
    })?;
    let what = format!(
        "{file}: signal {name} (message id {id}, {} bytes)",
        message.size
    );
    if let MultiplexIndicator::MultiplexedSignal(switch)
    | MultiplexIndicator::MultiplexorAndMultiplexedSignal(switch) = signal.multiplexer_indicator
    {
        bail!("{what}: the signal is multiplexed (m{switch}); rtdas reads plain signals only");
    }
    if let Some(
        kind @ (SignalExtendedValueType::IEEEfloat32Bit | SignalExtendedValueType::IEEEdouble64bit),
    ) = dbc.extended_value_type_for_signal(message.id, signal_name)
    {
        bail!("{what}: the signal is a floating-point value ({kind:?}, SIG_VALTYPE_); rtdas reads integer signals only");
    }
    let unit = match (SpeedUnit::parse(&signal.unit), unit_given) {
        (Ok(unit), None) => unit,
        (Ok(unit), Some(given)) if given == unit => unit,
        (Ok(_), Some(given)) => bail!(
            "{what}: the DBC gives its unit as {:?}, and --speed-unit says {given}; leave \
             --speed-unit out, or correct the DBC",
            signal.unit
        ),
        (Err(_), Some(given)) => given,
        (Err(error), None) => {
            bail!(
                "{what}: {error}; where the DBC lacks the signal's unit, give it with --speed-unit"
            )
        }
    };
    let codes = dbc
        .value_descriptions_for_signal(message.id, signal_name)
        .unwrap_or_default()
        .iter()
        .map(|entry| ValueCode {
            raw: i128::from(entry.id),
            description: entry.description.clone(),
        })
        .collect();
    let spec = SignalSpec {
        start_bit: signal.start_bit,
        length_bits: signal.size,
        byte_order: match signal.byte_order {
            can_dbc::ByteOrder::LittleEndian => ByteOrder::Intel,
            can_dbc::ByteOrder::BigEndian => ByteOrder::Motorola,
        },
        signed: signal.value_type == ValueType::Signed,
        factor: signal.factor,
        offset: signal.offset,
    };
    let layout = SignalLayout::new(spec, message.size).with_context(|| what.clone())?;
    Ok(SpeedSignal::new(id, layout, unit).with_codes(codes))
}

/// Reads and parses a DBC file: UTF-8 (a byte-order mark is skipped) or, failing that,
/// Windows-1252, the encoding of many DBC editors.
fn read(path: &Path) -> Result<Dbc> {
    let bytes =
        fs::read(path).with_context(|| format!("cannot read DBC file {}", path.display()))?;
    let text = match std::str::from_utf8(&bytes) {
        Ok(text) => Cow::Borrowed(text),
        Err(_) => can_dbc::decode_cp1252(&bytes).with_context(|| {
            format!(
                "DBC file {} is neither UTF-8 nor Windows-1252 text",
                path.display()
            )
        })?,
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    Dbc::try_from(text)
        .map_err(|error| anyhow!("cannot parse DBC file {}: {error}", path.display()))
}

/// What a DBC names: messages and signals.
trait Named {
    /// What it is, for messages: `message`.
    const KIND: &'static str;
    /// Its name in the file.
    fn name(&self) -> &str;
}

impl Named for Message {
    const KIND: &'static str = "message";
    fn name(&self) -> &str {
        &self.name
    }
}

impl Named for Signal {
    const KIND: &'static str = "signal";
    fn name(&self) -> &str {
        &self.name
    }
}

/// The item of `items` whose name is `wanted`, or why not: `has no message "X"; closest
/// messages: A, B (of 12)`, the names most like `wanted` first (case ignored).
fn named<'a, T: Named>(items: &'a [T], wanted: &str) -> Result<&'a T, String> {
    let kind = T::KIND;
    if let Some(item) = items.iter().find(|item| item.name() == wanted) {
        return Ok(item);
    }
    if items.is_empty() {
        return Err(format!("has no {kind} {wanted:?}; it has no {kind}s"));
    }
    let lower = wanted.to_lowercase();
    let mut ranked: Vec<(f64, &str)> = items
        .iter()
        .map(|item| {
            let name = item.name();
            let similarity = strsim::normalized_damerau_levenshtein(&lower, &name.to_lowercase());
            (similarity, name)
        })
        .collect();
    // Most similar first; equally similar in the file's order (the sort is stable).
    ranked.sort_by(|a, b| b.0.total_cmp(&a.0));
    let listed: Vec<&str> = ranked
        .iter()
        .take(NAMES_LISTED)
        .map(|(_, name)| *name)
        .collect();
    let mut text = format!(
        "has no {kind} {wanted:?}; closest {kind}s: {}",
        listed.join(", ")
    );
    if ranked.len() > listed.len() {
        text.push_str(&format!(" (of {})", ranked.len()));
    }
    Err(text)
}
