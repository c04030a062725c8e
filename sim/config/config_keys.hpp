// Config keys declared once. A group of keys is an X-macro list whose entries are
//
//   KEY(kind, Type, field, "key.path", option designators...)
//
// with kind one of integer, real, boolean, text, path, vector, choice (the Schema<Root> method
// that parses it, sim/config/schema.hpp), or records: a list of maps each validated by its own
// schema, which, with the doc string, takes the place of the designators
// (`KEY(records, std::vector<Item>, items, "items", item_schema(), "the items")`). The one list
// gives both the typed field (BLURSIM_CONFIG_FIELDS, inside the group's struct) and its schema
// entry with default, range, unit and meaning (BLURSIM_DECLARE_KEYS, in the schema builder), so
// a key is written in one place:
//
//   #define MY_GROUP_KEYS(KEY)  (each line but the last ends in a backslash)
//     KEY(integer, std::uint32_t, lanes, "shader.lanes", .def = 32, .min = 1, .unit = "lanes",
//         .doc = "SIMD lanes per core")
//   struct Shader { BLURSIM_CONFIG_FIELDS(MY_GROUP_KEYS) } shader;       // the typed struct
//   BLURSIM_DECLARE_KEYS(schema, BLURSIM_FIELD(shader), MY_GROUP_KEYS);  // its schema entries
//
// Keys are declared, parsed and written in list order: the resolved config (and so the config
// hash) follows it.
#pragma once

#define BLURSIM_CONFIG_FIELD(kind, Type, field, key_path, ...) Type field;
#define BLURSIM_CONFIG_FIELDS(LIST) LIST(BLURSIM_CONFIG_FIELD)

// `group` is an accessor of the group's struct in the root (BLURSIM_FIELD(timing), or
// BLURSIM_ROOT for keys of the root itself).
#define BLURSIM_DECLARE_KEYS(schema, group, LIST)                                               \
  do {                                                                                          \
    auto& blursim_schema_ = (schema);                                                           \
    using BlursimSchema_ [[maybe_unused]] = std::remove_reference_t<decltype(blursim_schema_)>; \
    [[maybe_unused]] auto blursim_group_ = group;                                               \
    LIST(BLURSIM_DECLARE_KEY)                                                                   \
  } while (false)
#define BLURSIM_ROOT ([](auto& root) -> auto& { return root; })

#define BLURSIM_DECLARE_KEY(kind, Type, field, key_path, ...) \
  BLURSIM_DECLARE_KEY_##kind(Type, field, key_path, __VA_ARGS__)
#define BLURSIM_KEY_ACCESSOR(field) \
  ([blursim_group_](auto& root) -> auto& { return blursim_group_(root).field; })
#define BLURSIM_DECLARE_KEY_integer(Type, field, key_path, ...) \
  blursim_schema_.integer(key_path, BLURSIM_KEY_ACCESSOR(field), {__VA_ARGS__});
#define BLURSIM_DECLARE_KEY_real(Type, field, key_path, ...) \
  blursim_schema_.real(key_path, BLURSIM_KEY_ACCESSOR(field), {__VA_ARGS__});
#define BLURSIM_DECLARE_KEY_boolean(Type, field, key_path, ...) \
  blursim_schema_.boolean(key_path, BLURSIM_KEY_ACCESSOR(field), {__VA_ARGS__});
#define BLURSIM_DECLARE_KEY_text(Type, field, key_path, ...) \
  blursim_schema_.text(key_path, BLURSIM_KEY_ACCESSOR(field), {__VA_ARGS__});
#define BLURSIM_DECLARE_KEY_path(Type, field, key_path, ...) \
  blursim_schema_.path(key_path, BLURSIM_KEY_ACCESSOR(field), {__VA_ARGS__});
#define BLURSIM_DECLARE_KEY_vector(Type, field, key_path, ...) \
  blursim_schema_.vector(key_path, BLURSIM_KEY_ACCESSOR(field), {__VA_ARGS__});
#define BLURSIM_DECLARE_KEY_choice(Type, field, key_path, ...)  \
  blursim_schema_.choice(key_path, BLURSIM_KEY_ACCESSOR(field), \
                         typename BlursimSchema_::template ChoiceOptions<Type>{__VA_ARGS__});
#define BLURSIM_DECLARE_KEY_records(Type, field, key_path, sub_schema, doc) \
  blursim_schema_.records(key_path, BLURSIM_KEY_ACCESSOR(field), sub_schema, doc);
