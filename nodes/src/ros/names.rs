//! ROS 2 names: node names, namespaces, and topic name expansion with remapping
//! (design article "Topic and Service name mapping to DDS": relative names are put in the
//! node's namespace, `~` is the node's private namespace).
use super::RosError;

fn valid_token(t: &str) -> bool {
    !t.is_empty()
        && t.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !t.starts_with(|c: char| c.is_ascii_digit())
        && !t.contains("__")
}

pub fn validate_node_name(name: &str) -> Result<(), RosError> {
    if valid_token(name) {
        Ok(())
    } else {
        Err(RosError::Name(format!("node name `{name}` must be letters, digits and single underscores, not starting with a digit")))
    }
}

/// `/`-rooted namespace without a trailing slash (`/` for the root).
pub fn normalize_namespace(ns: &str) -> Result<String, RosError> {
    let ns = if ns.starts_with('/') { ns.to_string() } else { format!("/{ns}") };
    if ns == "/" {
        return Ok(ns);
    }
    let ns = ns.trim_end_matches('/');
    if ns[1..].split('/').all(valid_token) {
        Ok(ns.to_string())
    } else {
        Err(RosError::Name(format!("namespace `{ns}` is not a valid ROS namespace")))
    }
}

pub fn fqn(namespace: &str, name: &str) -> String {
    if namespace == "/" { format!("/{name}") } else { format!("{namespace}/{name}") }
}

/// Expand a topic name to a fully qualified one for the node `name` in `namespace`.
pub fn expand(topic: &str, namespace: &str, name: &str) -> Result<String, RosError> {
    let full = if let Some(rest) = topic.strip_prefix('~') {
        let rest = rest.strip_prefix('/').unwrap_or(rest);
        if rest.is_empty() { fqn(namespace, name) } else { format!("{}/{rest}", fqn(namespace, name)) }
    } else if topic.starts_with('/') {
        topic.to_string()
    } else if namespace == "/" {
        format!("/{topic}")
    } else {
        format!("{namespace}/{topic}")
    };
    if full.len() > 1 && full[1..].split('/').all(valid_token) {
        Ok(full)
    } else {
        Err(RosError::Name(format!("topic name `{topic}` is not a valid ROS name")))
    }
}

/// Apply the first matching remapping rule (both sides expanded in the node's namespace).
pub fn resolve(topic: &str, namespace: &str, name: &str, remaps: &[(String, String)]) -> Result<String, RosError> {
    let full = expand(topic, namespace, name)?;
    for (from, to) in remaps {
        if expand(from, namespace, name)? == full {
            return expand(to, namespace, name);
        }
    }
    Ok(full)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expansion_and_remapping() {
        assert_eq!(expand("a", "/", "n").unwrap(), "/a");
        assert_eq!(expand("a/b", "/r", "n").unwrap(), "/r/a/b");
        assert_eq!(expand("/a", "/r", "n").unwrap(), "/a");
        assert_eq!(expand("~/a", "/r", "n").unwrap(), "/r/n/a");
        assert!(expand("a//b", "/", "n").is_err());
        assert!(expand("1a", "/", "n").is_err());
        let remaps = vec![("motor_states".to_string(), "/sim/motors".to_string())];
        assert_eq!(resolve("motor_states", "/", "n", &remaps).unwrap(), "/sim/motors");
        assert_eq!(resolve("/motor_states", "/", "n", &remaps).unwrap(), "/sim/motors");
        assert_eq!(resolve("motor_states", "/r", "n", &remaps).unwrap(), "/sim/motors");
        assert_eq!(resolve("other", "/r", "n", &remaps).unwrap(), "/r/other");
        assert_eq!(normalize_namespace("robot/").unwrap(), "/robot");
    }
}
