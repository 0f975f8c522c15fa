//! A small reader of `.msg` files (the ROS 2 message IDL): fields with their types,
//! default values and constants, comments removed. Used to check the Rust structs against
//! the `.msg` files, and by tools that need a type's field list from its schema text.

/// One line of a `.msg` file that declares something.
#[derive(Debug, Clone, PartialEq)]
pub enum MsgItem {
    /// `type name [default]`; `ty` has its package made explicit (`Point` in a
    /// geometry_msgs file becomes `geometry_msgs/Point`).
    Field { ty: String, name: String },
    /// `type NAME=value`.
    Constant { ty: String, name: String, value: String },
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {message}")]
pub struct MsgParseError {
    pub file: String,
    pub line: usize,
    pub message: String,
}

const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "string",
    "wstring",
];

/// Make a field type explicit: package for nested types of the same package, and the
/// `Header` shorthand of ROS 1 (`std_msgs/Header`).
fn qualify(ty: &str, package: &str) -> String {
    let (base, suffix) = match ty.find('[') {
        Some(i) => (&ty[..i], &ty[i..]),
        None => (ty, ""),
    };
    // Bounded strings `string<=10` keep their bound out of the base type.
    let base_name = base.split("<=").next().unwrap_or(base);
    let base = if PRIMITIVES.contains(&base_name) || base.contains('/') {
        base.to_string()
    } else if base == "Header" {
        "std_msgs/Header".to_string()
    } else {
        format!("{package}/{base}")
    };
    format!("{base}{suffix}")
}

/// Parse the text of a `.msg` file of `package`. `file` names it in errors.
pub fn parse_msg(text: &str, package: &str, file: &str) -> Result<Vec<MsgItem>, MsgParseError> {
    let mut items = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let err = |message: String| MsgParseError { file: file.to_string(), line: i + 1, message };
        // A `#` starts a comment except inside a string constant's value; our files and the
        // standard ones we use have no `#` in string values, so cut at the first one unless
        // the line is a string constant.
        let line = raw.trim();
        let is_string_const = line.starts_with("string") && line.contains('=');
        let line = if is_string_const { line } else { line.split('#').next().unwrap_or("").trim() };
        if line.is_empty() {
            continue;
        }
        let (ty, rest) = line.split_once(char::is_whitespace).ok_or_else(|| err(format!("`{line}` has a type but no name")))?;
        let rest = rest.trim();
        if let Some((name, value)) = rest.split_once('=') {
            let name = name.trim();
            if name.is_empty() || !name.chars().all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_') {
                return Err(err(format!("constant name `{name}` must be UPPER_CASE")));
            }
            items.push(MsgItem::Constant { ty: qualify(ty, package), name: name.to_string(), value: value.trim().to_string() });
        } else {
            let name = rest.split_whitespace().next().unwrap_or("");
            if name.is_empty() || !name.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_') {
                return Err(err(format!("field name `{name}` must be lower_snake_case")));
            }
            items.push(MsgItem::Field { ty: qualify(ty, package), name: name.to_string() });
        }
    }
    Ok(items)
}

/// The fields of a parsed file, `(type, name)`.
pub fn fields(items: &[MsgItem]) -> Vec<(String, String)> {
    items
        .iter()
        .filter_map(|i| match i {
            MsgItem::Field { ty, name } => Some((ty.clone(), name.clone())),
            _ => None,
        })
        .collect()
}

/// The constants of a parsed file, `(type, name, value)`.
pub fn constants(items: &[MsgItem]) -> Vec<(String, String, String)> {
    items
        .iter()
        .filter_map(|i| match i {
            MsgItem::Constant { ty, name, value } => Some((ty.clone(), name.clone(), value.clone())),
            _ => None,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_fields_defaults_constants_and_comments() {
        let text = "# c\nuint8 A=1 # one\nfloat64 w 1   # default\nPoint[] p\nHeader h\nstd_msgs/Header h2\nfloat64[36] cov\n";
        let items = parse_msg(text, "geometry_msgs", "t.msg").unwrap();
        assert_eq!(
            fields(&items),
            vec![
                ("float64".into(), "w".into()),
                ("geometry_msgs/Point[]".into(), "p".into()),
                ("std_msgs/Header".into(), "h".into()),
                ("std_msgs/Header".into(), "h2".into()),
                ("float64[36]".into(), "cov".into()),
            ]
        );
        assert_eq!(constants(&items), vec![("uint8".into(), "A".into(), "1".into())]);
    }

    #[test]
    fn bad_lines_name_file_and_line() {
        let e = parse_msg("float64 x\nfloat64\n", "p", "f.msg").unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("f.msg", 2));
        assert!(parse_msg("float64 BadName\n", "p", "f.msg").is_err());
    }
}
